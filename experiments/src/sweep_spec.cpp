// Validation of a sweep spec (every mistake at its line, before any run) and
// its expansion into runs with stable seeds.
#include "gdl/experiments/sweep.hpp"

#include "gdl/diagnostics.hpp"
#include "gdl/length_unit.hpp"
#include "sweep_spec_tree.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

namespace gdl::experiments {

const std::vector<std::string> kSweepOptions = {"duration", "dt",     "speed",     "heading",
                                                "turn",     "gait",   "placement", "collisions",
                                                "physics",  "medium", "seed"};

namespace {

namespace fs = std::filesystem;
using spec::Member;
using spec::Node;

class SpecReader {
public:
    SpecReader(std::string path, std::string text)
        : path_(std::move(path)), text_(std::move(text)) {}

    [[noreturn]] void fail(std::uint32_t line, std::uint32_t column,
                           const std::string& message) const {
        Diagnostic d;
        d.file = path_;
        d.line = line;
        d.column = column;
        d.message = message;
        std::istringstream in(text_);
        std::string s;
        for (std::uint32_t i = 0; i < line && std::getline(in, s); ++i) {}
        d.source_line = s;
        d.caret = column;
        throw ParseError(std::move(d));
    }
    [[noreturn]] void fail(const Node& n, const std::string& message) const {
        fail(n.line, n.column, message);
    }
    [[noreturn]] void fail(const Member& m, const std::string& message) const {
        fail(m.line, m.column, message);
    }

    void expect(const Node& n, Node::Kind k, const std::string& what) const {
        if (n.kind != k) fail(n, what + " must be " + Node::name_of(k) + ", not " + n.kind_name());
    }

    // The members of `table`, each key checked against `known`.
    void check_keys(const Node& table, const std::vector<std::string>& known,
                    const std::string& where) const {
        for (const Member& m : table.members) {
            if (std::find(known.begin(), known.end(), m.key) != known.end()) continue;
            std::string list;
            for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
            fail(m, "unknown " + where + " '" + m.key + "' (known: " + list + ")");
        }
    }

    // A value or a list of values, never an empty list.
    std::vector<const Node*> values(const Member& m, bool allow_empty) const {
        std::vector<const Node*> out;
        if (m.value.kind == Node::Kind::array) {
            for (const Node& e : m.value.items) out.push_back(&e);
            if (out.empty() && !allow_empty)
                fail(m, "'" + m.key + "' is an empty list: the sweep would have no runs");
        } else {
            out.push_back(&m.value);
        }
        return out;
    }

    std::string option_value(const Member& m, const Node& v) const {
        const std::string& o = m.key;
        auto number = [&](double lo, double hi, const char* range) {
            if (!v.is_number()) fail(v, "'" + o + "' takes numbers, not " + v.kind_name());
            if (!std::isfinite(v.number) || v.number < lo || v.number > hi)
                fail(v, "'" + o + "' = " + v.text + " is out of range (" + range + ")");
            return v.text;
        };
        auto word = [&](const std::vector<std::string>& allowed) {
            const std::string& w = v.text;  // placement = 1994 unquoted reads as its name
            if (v.kind != Node::Kind::string && v.kind != Node::Kind::integer)
                fail(v, "'" + o + "' takes names, not " + v.kind_name());
            if (std::find(allowed.begin(), allowed.end(), w) == allowed.end()) {
                std::string list;
                for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
                fail(v, "unknown " + o + " '" + w + "' (known: " + list + ")");
            }
            return w;
        };
        const double inf = HUGE_VAL;
        if (o == "duration" || o == "dt")
            return number(std::nextafter(0.0, 1.0), inf, "more than 0");
        if (o == "speed") return number(0, 1, "0 to 1, a fraction of MAX_SPEED");
        if (o == "heading" || o == "turn") return number(-inf, inf, "a finite number");
        if (o == "gait") return word({"tripod", "wave", "ripple"});
        if (o == "placement") return word({"1994", "improved"});
        if (o == "collisions") return word({"off", "report", "avoid"});
        // physics off: the kinematic walk alone; mujoco: --physics mujoco.
        if (o == "physics") return word({"off", "mujoco"});
        if (o == "medium") return word({"water", "air"});
        // seed: replicates; each value is mixed into the run's derived seed.
        if (v.kind != Node::Kind::integer || v.integer < 0)
            fail(v, "'seed' takes integers of 0 or more, not " + v.kind_name());
        return v.text;
    }

    std::vector<SweepAxis> axes(const Node& options) const {
        expect(options, Node::Kind::table, "[options]");
        check_keys(options, kSweepOptions, "option");
        std::vector<SweepAxis> out;
        for (const std::string& name : kSweepOptions) {
            for (const Member& m : options.members) {
                if (m.key != name) continue;
                SweepAxis a{name, {}};
                for (const Node* v : values(m, false)) {
                    std::string text = option_value(m, *v);
                    if (std::find(a.values.begin(), a.values.end(), text) != a.values.end())
                        fail(*v, "'" + name + "' lists " + text + " twice");
                    a.values.push_back(text);
                }
                out.push_back(std::move(a));
            }
        }
        return out;
    }

    std::vector<std::string> files(const Member& m, const fs::path& base,
                                   std::string& given) const {
        std::vector<std::string> out;
        for (const Node* v : values(m, true)) {
            given += m.key + "=" + v->text + "\n";
            if (v->kind != Node::Kind::string)
                fail(*v, "'" + m.key + "' takes file names, not " + v->kind_name());
            fs::path p = fs::path(v->text).is_absolute() ? fs::path(v->text) : base / v->text;
            std::error_code ec;
            if (!fs::is_regular_file(p, ec))
                fail(*v, "world file '" + v->text + "' does not exist (looked for " +
                             p.lexically_normal().string() + ")");
            out.push_back(fs::absolute(p).lexically_normal().string());
        }
        return out;
    }

    // A world's start: [x, z] cm or [x, z, heading] degrees, finite numbers.
    std::string start_value(const Node& v) const {
        const char* what = "a world's 'start' is [x, z] or [x, z, heading]: cm, cm, degrees";
        if (v.kind != Node::Kind::array || v.items.size() < 2 || v.items.size() > 3) fail(v, what);
        std::string out;
        for (const Node& n : v.items) {
            if (!n.is_number() || !std::isfinite(n.number)) fail(n, what);
            out += (out.empty() ? "" : ",") + n.text;
        }
        return out;
    }

    std::vector<SweepWorld> worlds(const Member& m, const fs::path& base) const {
        expect(m.value, Node::Kind::array, "'worlds'");
        if (m.value.items.empty())
            fail(m, "'worlds' is an empty list: the sweep would have no runs");
        std::vector<SweepWorld> out;
        for (const Node& w : m.value.items) {
            expect(w, Node::Kind::table, "each world");
            check_keys(w, {"name", "terrain", "water", "library", "start", "unit", "up"},
                       "world key");
            SweepWorld world;
            const Node* name = w.find("name");
            if (!name) fail(w, "a world needs a name");
            expect(*name, Node::Kind::string, "a world's name");
            bool ok = !name->text.empty() &&
                      std::all_of(name->text.begin(), name->text.end(), [](unsigned char c) {
                          return std::isalnum(c) || c == '_' || c == '.' || c == '-';
                      });
            if (!ok) fail(*name, "a world's name is made of letters, digits, '_', '.' and '-'");
            for (const SweepWorld& other : out)
                if (other.name == name->text)
                    fail(*name, "two worlds are named '" + name->text + "'");
            world.name = name->text;
            for (const char* kind :
                 {"terrain", "water", "library"}) {  // a fixed order for the hash
                for (const Member& f : w.members) {
                    if (f.key != kind) continue;
                    std::vector<std::string> found = files(f, base, world.files_as_given);
                    if (f.key == "terrain") world.terrain = found;
                    if (f.key == "water") world.water = found;
                    if (f.key == "library") world.libraries = found;
                }
            }
            if (const Node* start = w.find("start")) world.start = start_value(*start);
            if (const Node* unit = w.find("unit")) {
                if (unit->kind != Node::Kind::string || !metres_per_unit(unit->text))
                    fail(*unit, "a world's 'unit' is a length unit: " + known_length_units());
                world.unit = unit->text;
            }
            if (const Node* up = w.find("up")) {
                if (up->kind != Node::Kind::string || (up->text != "y" && up->text != "z"))
                    fail(*up, "a world's 'up' is \"y\" or \"z\"");
                world.up = up->text;
            }
            out.push_back(std::move(world));
        }
        return out;
    }

    void outputs(const Node& table, SweepSpec& s) const {
        expect(table, Node::Kind::table, "[outputs]");
        check_keys(table, {"csv", "plot", "record", "record_world"}, "output");
        for (const Member& m : table.members) {
            expect(m.value, Node::Kind::boolean, "'" + m.key + "'");
            bool on = m.value.boolean;
            if (m.key == "csv") s.csv = on;
            if (m.key == "plot") s.plot = on;
            if (m.key == "record") s.record = on;
            if (m.key == "record_world") s.record_world = on;
        }
    }

    SweepSpec read(const Node& root) const {
        SweepSpec s;
        s.path = path_;
        fs::path base = fs::absolute(fs::path(path_)).parent_path();
        check_keys(root, {"name", "seed", "options", "outputs", "worlds"}, "key");
        bool have_worlds = false, have_options = false;
        for (const Member& m : root.members) {
            if (m.key == "name") {
                expect(m.value, Node::Kind::string, "'name'");
                s.name = m.value.text;
            } else if (m.key == "seed") {
                if (m.value.kind != Node::Kind::integer || m.value.integer < 0)
                    fail(m.value, "'seed' must be an integer of 0 or more");
                s.seed = static_cast<std::uint64_t>(m.value.integer);
            } else if (m.key == "options") {
                s.axes = axes(m.value);
                have_options = true;
            } else if (m.key == "outputs") {
                outputs(m.value, s);
            } else if (m.key == "worlds") {
                s.worlds = worlds(m, base);
                have_worlds = true;
            }
        }
        if (!have_worlds)
            fail(1, 0,
                 "the spec names no worlds (add [[worlds]] with name = \"bundled\" for the bundled "
                 "one)");
        if (!have_options) fail(1, 0, "the spec has no [options] table");
        const auto axis = [&](const std::string& name) {
            return std::find_if(s.axes.begin(), s.axes.end(),
                                [&](const SweepAxis& a) { return a.option == name; });
        };
        if (axis("medium") != s.axes.end()) {
            const auto physics = axis("physics");
            if (physics == s.axes.end() || std::find(physics->values.begin(), physics->values.end(),
                                                     "mujoco") == physics->values.end()) {
                for (const Member& m : root.find("options")->members)
                    if (m.key == "medium")
                        fail(m, "'medium' is the physics' medium: it needs physics = \"mujoco\"");
            }
        }
        if (s.name.empty()) s.name = fs::path(path_).stem().string();
        return s;
    }

private:
    std::string path_, text_;
};

// The odometer over the axes, the last turning fastest; false once it wraps.
bool next_combination(std::vector<std::size_t>& pick, const std::vector<SweepAxis>& axes) {
    for (std::size_t a = axes.size(); a-- > 0;) {
        if (++pick[a] < axes[a].values.size()) return true;
        pick[a] = 0;
    }
    return false;
}

std::uint64_t fnv1a(const std::string& s) {
    std::uint64_t h = 1469598103934665603ull;
    for (unsigned char c : s) {
        h ^= c;
        h *= 1099511628211ull;
    }
    return h;
}

// SplitMix64's finalizer: FNV's low bits are weak for short, similar texts.
std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
}

}  // namespace

SweepSpec load_sweep_spec(const std::string& path) {
    std::string text;
    Node root = spec::read_spec_file(path, &text);
    return SpecReader(path, text).read(root);
}

std::vector<SweepRun> expand_sweep(const SweepSpec& spec) {
    std::vector<SweepRun> runs;
    std::vector<std::size_t> pick(spec.axes.size(), 0);
    for (const SweepWorld& world : spec.worlds) {
        std::fill(pick.begin(), pick.end(), 0);
        while (true) {
            SweepRun r;
            r.index = runs.size();
            r.world = world.name;
            std::string key = "aquasim-sweep/1\nseed=" + std::to_string(spec.seed) +
                              "\nworld=" + world.name + "\n" + world.files_as_given;
            for (const std::string& f : world.terrain)
                r.args.insert(r.args.end(), {"--terrain", f});
            for (const std::string& f : world.water) r.args.insert(r.args.end(), {"--water", f});
            for (const std::string& f : world.libraries)
                r.args.insert(r.args.end(), {"--library", f});
            if (!world.unit.empty()) {
                // As the start: only a unit given is part of the key.
                key += "unit=" + world.unit + "\n";
                r.args.insert(r.args.end(), {"--world-unit", world.unit});
            }
            if (!world.up.empty()) {
                key += "up=" + world.up + "\n";
                r.args.insert(r.args.end(), {"--world-up", world.up});
            }
            if (!world.start.empty()) {
                // Only a start given is part of the key: the worlds without
                // one keep the runs (and seeds) they had before starts existed.
                key += "start=" + world.start + "\n";
                r.args.push_back("--start=" + world.start);  // a negative x is no option
            }
            // A kinematic run (physics off) has no medium: it runs once, for
            // the medium listed first, and its medium is left empty.
            bool kinematic = false, repeated = false;
            for (std::size_t a = 0; a < spec.axes.size(); ++a)
                kinematic |=
                    spec.axes[a].option == "physics" && spec.axes[a].values[pick[a]] == "off";
            for (std::size_t a = 0; a < spec.axes.size(); ++a) {
                const std::string& option = spec.axes[a].option;
                std::string v = spec.axes[a].values[pick[a]];
                if (option == "medium" && kinematic) {
                    repeated = pick[a] > 0;
                    v.clear();
                }
                r.params.emplace_back(option, v);
                key += option + "=" + v + "\n";
                if (option == "seed" || v.empty() || (option == "physics" && v == "off")) continue;
                r.args.insert(r.args.end(), {"--" + option, v});
            }
            if (repeated) {
                if (!next_combination(pick, spec.axes)) break;
                continue;
            }
            std::uint64_t h = mix(fnv1a(key));
            // 32 bits: every integer type a --seed option could be read into holds it.
            r.seed = h >> 32;
            char hex[17];
            std::snprintf(hex, sizeof hex, "%012llx",
                          static_cast<unsigned long long>(h & 0xffffffffffffull));
            r.id = world.name + "-" + hex;
            r.args.insert(r.args.end(), {"--seed", std::to_string(r.seed)});
            runs.push_back(std::move(r));
            if (!next_combination(pick, spec.axes)) break;
        }
    }
    return runs;
}

}  // namespace gdl::experiments
