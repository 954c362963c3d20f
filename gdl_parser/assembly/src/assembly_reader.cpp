// Reader of the assembly text format (docs/assembly.md). Line-oriented: one
// statement a line, so an error is reported where it stands and a missing
// operand at the end of its own line, never on the next statement.
#include "gdl/assembly.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

namespace gdl {
namespace {

namespace fs = std::filesystem;

struct Token {
    std::string text;
    std::uint32_t line = 0, column = 0;
    bool quoted = false;
};
using Line = std::vector<Token>;

struct Template {
    std::vector<std::string> params;
    std::vector<Line> body;
    std::set<std::string> declared;  // frame names the body declares
};

// While a template body is being expanded: who is being instanced, and how
// template-local names map to instance names.
struct Expansion {
    std::string instance;
    const Template* tmpl = nullptr;
};

class Reader {
public:
    Reader(std::string_view text, std::string name, std::string base_dir)
        : text_(text), name_(std::move(name)), base_dir_(std::move(base_dir)) {}

    Assembly run() {
        out_.file = name_;
        std::vector<Line> lines = lex();
        for (std::size_t i = 0; i < lines.size(); ++i) {
            const Line& l = lines[i];
            if (l[0].text == "template") {
                i = read_template(lines, i);
                continue;
            }
            if (l[0].text == "end") fail(l[0], "'end' without a 'template'");
            statement(l, nullptr);
        }
        if (out_.name.empty()) fail_at(1, 1, "missing 'assembly NAME' statement");
        if (out_.frames.empty()) fail_at(1, 1, "the assembly has no 'root' frame");
        return std::move(out_);
    }

private:
    std::string_view text_;
    std::string name_, base_dir_;
    std::vector<std::string_view> source_lines_;
    Assembly out_;
    std::map<std::string, Template> templates_;
    std::set<std::string> instances_;

    [[noreturn]] void fail_at(std::uint32_t line, std::uint32_t column, std::string msg) const {
        Diagnostic d;
        d.severity = Severity::Error;
        d.file = name_;
        d.line = line;
        d.column = column;
        d.message = std::move(msg);
        if (line >= 1 && line <= source_lines_.size()) {
            d.source_line = std::string(source_lines_[line - 1]);
            d.caret = column;
        }
        throw ParseError(std::move(d));
    }
    [[noreturn]] void fail(const Token& t, std::string msg) const {
        fail_at(t.line, t.column, std::move(msg));
    }

    std::vector<Line> lex() {
        std::vector<Line> lines;
        std::size_t start = 0;
        std::uint32_t lineno = 0;
        while (start <= text_.size()) {
            std::size_t nl = text_.find('\n', start);
            if (nl == std::string_view::npos) nl = text_.size();
            std::string_view s = text_.substr(start, nl - start);
            if (!s.empty() && s.back() == '\r') s.remove_suffix(1);
            source_lines_.push_back(s);
            ++lineno;
            Line l = lex_line(s, lineno);
            if (!l.empty()) lines.push_back(std::move(l));
            start = nl + 1;
        }
        return lines;
    }

    Line lex_line(std::string_view s, std::uint32_t lineno) const {
        Line l;
        std::size_t i = 0;
        while (i < s.size()) {
            char c = s[i];
            if (c == ' ' || c == '\t') {
                ++i;
                continue;
            }
            if (c == '#') break;  // comment to end of line
            Token t;
            t.line = lineno;
            t.column = std::uint32_t(i + 1);
            if (c == '"') {
                std::size_t close = s.find('"', i + 1);
                if (close == std::string_view::npos)
                    fail_at(lineno, t.column, "unterminated string");
                t.text = std::string(s.substr(i + 1, close - i - 1));
                t.quoted = true;
                i = close + 1;
            } else {
                std::size_t j = i;
                while (j < s.size() && s[j] != ' ' && s[j] != '\t' && s[j] != '#') ++j;
                t.text = std::string(s.substr(i, j - i));
                i = j;
            }
            l.push_back(std::move(t));
        }
        return l;
    }

    std::size_t read_template(const std::vector<Line>& lines, std::size_t i) {
        const Line& head = lines[i];
        Cursor c{this, head, 1, nullptr};
        std::string name = c.name("a template name");
        if (templates_.count(name)) fail(head[1], "template '" + name + "' is already defined");
        Template t;
        while (!c.done()) t.params.push_back(c.name("a parameter name"));
        for (++i; i < lines.size(); ++i) {
            const Line& l = lines[i];
            const std::string& kw = l[0].text;
            if (kw == "end") {
                if (l.size() > 1) fail(l[1], "unexpected '" + l[1].text + "' after 'end'");
                templates_.emplace(name, std::move(t));
                return i;
            }
            if (kw != "scs" && kw != "joint" && kw != "free" && kw != "attach" && kw != "balljoint")
                fail(l[0],
                     "'" + kw +
                         "' is not allowed in a template (scs, joint, free, attach, balljoint)");
            if (kw != "attach" && kw != "balljoint" && l.size() > 1) t.declared.insert(l[1].text);
            t.body.push_back(l);
        }
        fail(head[0], "template '" + name + "' has no 'end'");
    }

    // Reads the operands of one statement, substituting template parameters.
    struct Cursor {
        const Reader* r;
        const Line& l;
        std::size_t i;
        const Expansion* x;

        bool done() const { return i >= l.size(); }
        // The next token; at the end of the line, an error naming `what`.
        const Token& peek(const char* what = "more") const {
            if (done()) missing(what);
            return l[i];
        }
        [[noreturn]] void missing(const std::string& what) const {
            const Token& last = l.back();
            r->fail_at(last.line,
                       last.column + std::uint32_t(last.text.size()) + (last.quoted ? 2 : 0),
                       "expected " + what + " at the end of the line");
        }
        Token take(const std::string& what) {
            if (done()) missing(what);
            Token t = l[i++];
            if (!t.quoted) t.text = r->substitute(t, x);
            return t;
        }
        std::string name(const std::string& what) {
            Token t = take(what);
            if (!is_name(t.text)) r->fail(t, "expected " + what + ", found '" + t.text + "'");
            return t.text;
        }
        double number(const std::string& what) {
            Token t = take(what);
            const char* b = t.text.c_str();
            char* e = nullptr;
            errno = 0;
            double v = std::strtod(b, &e);
            if (t.quoted || e == b || *e != '\0' || !std::isfinite(v) || errno == ERANGE ||
                t.text.find_first_of("xXnNiI") != std::string::npos)
                r->fail(t, "expected " + what + ", found '" + t.text + "'");
            return v;
        }
        void end() const {
            if (!done()) r->fail(l[i], "unexpected '" + l[i].text + "'");
        }
    };

    static bool is_name(const std::string& s) {
        if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_'))
            return false;
        for (char ch : s)
            if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '.' ||
                  ch == '-'))
                return false;
        return true;
    }

    // Replaces each $param in the token by the instance's argument.
    std::string substitute(const Token& t, const Expansion* x) const {
        std::size_t d = t.text.find('$');
        if (d == std::string::npos) return t.text;
        if (!x) fail_at(t.line, t.column + std::uint32_t(d), "'$' outside a template");
        std::string out;
        std::size_t i = 0;
        while (d != std::string::npos) {
            out.append(t.text, i, d - i);
            std::size_t j = d + 1;
            while (j < t.text.size() &&
                   (std::isalnum(static_cast<unsigned char>(t.text[j])) || t.text[j] == '_'))
                ++j;
            std::string p = t.text.substr(d + 1, j - d - 1);
            auto& ps = x->tmpl->params;
            auto it = std::find(ps.begin(), ps.end(), p);
            if (it == ps.end())
                fail_at(
                    t.line, t.column + std::uint32_t(d),
                    "unknown template parameter '$" + p + "' (in instance " + x->instance + ")");
            out += args_->at(std::size_t(it - ps.begin()));
            i = j;
            d = t.text.find('$', i);
        }
        out.append(t.text, i, std::string::npos);
        return out;
    }
    const std::vector<std::string>* args_ = nullptr;  // of the expansion under way

    std::string resolve_path(const Token& t) const {
        fs::path p(t.text);
        if (p.is_relative()) p = fs::path(base_dir_) / p;
        std::error_code ec;
        if (!fs::is_regular_file(p, ec)) fail(t, "cannot find file '" + t.text + "'");
        return p.lexically_normal().string();
    }

    // A frame name as declared (prefixed inside an instance) or referenced.
    std::string declared_name(const std::string& n, const Expansion* x) const {
        return x ? x->instance + "." + n : n;
    }
    int referenced_frame(const Token& t, const std::string& n, const Expansion* x) const {
        std::string full = (x && x->tmpl->declared.count(n)) ? x->instance + "." + n : n;
        int f = out_.find_frame(full);
        if (f < 0)
            fail(t,
                 "unknown frame '" + full + "'" + (x ? " (in instance " + x->instance + ")" : ""));
        return f;
    }

    void statement(const Line& l, const Expansion* x) {
        const std::string& kw = l[0].text;
        Cursor c{this, l, 1, x};
        if (out_.name.empty() && kw != "assembly")
            fail(l[0], "the file must begin with 'assembly NAME', found '" + kw + "'");
        if (kw == "assembly") {
            if (!out_.name.empty()) fail(l[0], "'assembly' given twice");
            out_.name = c.name("the assembly's name");
        } else if (kw == "units") {
            out_.units = c.name("a unit name");
        } else if (kw == "library") {
            Token t = c.take("a library file name");
            out_.libraries.push_back(resolve_path(t));
        } else if (kw == "part") {
            Token nt = c.peek("a part name");
            AssemblyPart p;
            p.name = c.name("a part name");
            if (out_.find_part(p.name) >= 0 || out_.find_lod(p.name) >= 0)
                fail(nt, "'" + p.name + "' is already defined");
            Token ft = c.take("a file name");
            p.file = ft.text;
            p.path = resolve_path(ft);
            p.loc = {nt.line, nt.column};
            out_.parts.push_back(std::move(p));
        } else if (kw == "lod") {
            lod(c, l);
        } else if (kw == "root") {
            if (!out_.frames.empty()) fail(l[0], "the assembly has a root frame already");
            AssemblyFrame f;
            f.kind = FrameKind::Root;
            f.name = c.name("the root frame's name");
            f.loc = {l[0].line, l[0].column};
            out_.frames.push_back(std::move(f));
        } else if (kw == "scs" || kw == "joint" || kw == "free") {
            frame(c, l, x);
        } else if (kw == "attach") {
            Token ft = c.peek("a frame name");
            int f = referenced_frame(ft, c.name("a frame name"), x);
            if (c.done()) c.missing("a part or lod name");
            while (!c.done()) {
                Token gt = c.peek();
                std::string g = c.name("a part or lod name");
                if (int p = out_.find_part(g); p >= 0)
                    out_.frames[f].parts.push_back(p);
                else if (int d = out_.find_lod(g); d >= 0)
                    out_.frames[f].lods.push_back(d);
                else
                    fail(gt, "unknown part or lod '" + g + "'");
            }
        } else if (kw == "balljoint") {
            balljoint(c);
        } else if (kw == "instance") {
            instance(c, l);
        } else {
            fail(l[0], "unknown statement '" + kw + "'");
        }
        c.end();
    }

    // `balljoint FRAME LIMIT_DEG`: the free frame FRAME (a foot pad) is held by
    // a ball joint that lets it tilt at most LIMIT_DEG from the limb carrying it.
    void balljoint(Cursor& c) {
        Token ft = c.peek("a frame name");
        int f = referenced_frame(ft, c.name("a frame name"), c.x);
        AssemblyFrame& frame = out_.frames[std::size_t(f)];
        if (frame.kind != FrameKind::Free)
            fail(ft, "the ball joint's frame '" + frame.name + "' is not a free frame");
        if (frame.has_tilt_limit) fail(ft, "frame '" + frame.name + "' has a ball joint already");
        Token lt = c.peek("the tilt limit in degrees");
        double limit = c.number("the tilt limit in degrees");
        if (!(limit > 0 && limit < 90))
            fail(lt, "a ball-joint limit must lie between 0 and 90 degrees");
        frame.has_tilt_limit = true;
        frame.tilt_limit = limit;
    }

    void lod(Cursor& c, const Line& l) {
        AssemblyLod d;
        Token nt = c.peek("a lod name");
        d.name = c.name("a lod name");
        if (out_.find_part(d.name) >= 0 || out_.find_lod(d.name) >= 0)
            fail(nt, "'" + d.name + "' is already defined");
        d.loc = {nt.line, nt.column};
        while (!c.done() && c.peek().text != ":") {
            Token rt = c.peek();
            double r = c.number("a range or ':'");
            if (r < 0) fail(rt, "a lod range must not be negative");
            if (!d.ranges.empty() && r <= d.ranges.back()) fail(rt, "lod ranges must ascend");
            d.ranges.push_back(r);
        }
        c.take("':' and the lod's parts");
        while (!c.done()) {
            Token pt = c.peek();
            int p = out_.find_part(c.name("a part name"));
            if (p < 0) fail(pt, "unknown part '" + pt.text + "'");
            d.parts.push_back(p);
        }
        if (d.parts.empty()) c.missing("a part name");
        if (d.ranges.size() != d.parts.size() + 1)
            fail(l[0], "a lod of " + std::to_string(d.parts.size()) + " parts needs " +
                           std::to_string(d.parts.size() + 1) + " ranges, found " +
                           std::to_string(d.ranges.size()));
        out_.lods.push_back(std::move(d));
    }

    void frame(Cursor& c, const Line& l, const Expansion* x) {
        if (out_.frames.empty()) fail(l[0], "the root frame must come before '" + l[0].text + "'");
        const std::string& kw = l[0].text;
        AssemblyFrame f;
        f.kind = kw == "scs"     ? FrameKind::Static
                 : kw == "joint" ? FrameKind::Joint
                                 : FrameKind::Free;
        Token nt = c.peek("a frame name");
        f.name = declared_name(c.name("a frame name"), x);
        if (out_.find_frame(f.name) >= 0) fail(nt, "frame '" + f.name + "' is already defined");
        f.loc = {nt.line, nt.column};
        Token pt = c.peek("the parent frame's name");
        f.parent = referenced_frame(pt, c.name("the parent frame's name"), x);
        if (f.kind == FrameKind::Joint) {
            std::set<std::string> seen;
            while (!c.done()) {
                Token kt = c.peek();
                std::string k = c.name("'offset', 'limits' or 'rest'");
                if (!seen.insert(k).second) fail(kt, "'" + k + "' given twice");
                if (k == "offset")
                    f.angle_offset = c.number("an angle in degrees");
                else if (k == "rest")
                    f.rest = c.number("an angle in degrees");
                else if (k == "limits") {
                    f.has_limits = true;
                    f.min = c.number("the lower limit in degrees");
                    Token mt = c.peek("the upper limit in degrees");
                    f.max = c.number("the upper limit in degrees");
                    if (f.max < f.min) fail(mt, "the upper limit is below the lower one");
                } else
                    fail(kt, "expected 'offset', 'limits' or 'rest', found '" + k + "'");
            }
            if (f.has_limits && (f.rest < f.min || f.rest > f.max))
                fail(nt, "the rest angle of '" + f.name + "' is outside its limits");
        } else {
            while (!c.done()) f.offset = f.offset * step(c);
        }
        out_.frames.push_back(std::move(f));
    }

    Mat4d step(Cursor& c) {
        Token st = c.peek();
        std::string s = c.name("'translate' or 'rotate'");
        if (s == "translate") {
            double tx = c.number("x"), ty = c.number("y"), tz = c.number("z");
            return translation(Vec3d(tx, ty, tz));
        }
        if (s == "rotate") {
            Token at = c.peek("an axis x, y or z");
            std::string a = c.name("an axis x, y or z");
            int axis = a == "x" ? 0 : a == "y" ? 1 : a == "z" ? 2 : -1;
            if (axis < 0) fail(at, "expected an axis x, y or z, found '" + a + "'");
            return rotation(axis, c.number("an angle in degrees"));
        }
        fail(st, "expected 'translate' or 'rotate', found '" + s + "'");
    }

    void instance(Cursor& c, const Line& l) {
        Token nt = c.peek("an instance name");
        std::string name = c.name("an instance name");
        if (!instances_.insert(name).second) fail(nt, "instance '" + name + "' is already defined");
        Token tt = c.peek("a template name");
        std::string tn = c.name("a template name");
        auto it = templates_.find(tn);
        if (it == templates_.end()) fail(tt, "unknown template '" + tn + "'");
        std::vector<std::string> args;
        while (!c.done()) args.push_back(c.take("an argument").text);
        if (args.size() != it->second.params.size())
            fail(l[0], "template '" + tn + "' takes " + std::to_string(it->second.params.size()) +
                           " arguments, found " + std::to_string(args.size()));
        Expansion x{name, &it->second};
        const std::vector<std::string>* saved = args_;
        args_ = &args;
        for (const Line& bl : it->second.body) statement(bl, &x);
        args_ = saved;
    }
};

}  // namespace

Assembly parse_assembly(std::string_view text, const std::string& name,
                        const std::string& base_dir) {
    return Reader(text, name, base_dir).run();
}

bool is_assembly_path(const std::string& path) {
    const auto slash = path.find_last_of('/');
    const auto dot = path.rfind('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return false;
    std::string ext = path.substr(dot);
    for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
    return ext == ".assembly";
}

Assembly read_assembly(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error("cannot open assembly file '" + path + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    std::string dir = fs::path(path).parent_path().string();
    return parse_assembly(ss.str(), path, dir.empty() ? "." : dir);
}

}  // namespace gdl
