#include "lower.hpp"
#include "parse.hpp"

#include <algorithm>
#include <filesystem>
#include <sys/stat.h>

namespace fs = std::filesystem;

namespace gdl {

Session::Session(LoadOptions options) : impl_(new Impl) { impl_->options = std::move(options); }
Session::~Session() { delete impl_; }
Scene& Session::scene() { return impl_->scene; }
const Scene& Session::scene() const { return impl_->scene; }
Diagnostics& Session::diagnostics() { return impl_->diagnostics; }
const LoadOptions& Session::options() const { return impl_->options; }

std::uint32_t Session::load(const std::string& path) {
    return impl_->load_file(path, -1, detail::RowMat4::Identity(), CurrentState{}, nullptr, 0);
}

std::uint32_t Session::load_text(std::string_view text, const std::string& name,
                                 const std::string& base_dir) {
    auto src = detail::SourceText::from_memory(text, name);
    // The text stands for the file of its name: it is a level of nesting, and
    // a unit that loads that file again closes a cycle, as on disk.
    std::error_code ec;
    std::string canon = fs::weakly_canonical(fs::path(name), ec).string();
    impl_->include_stack.push_back(ec ? name : canon);
    struct Pop {
        std::vector<std::string>& s;
        ~Pop() { s.pop_back(); }
    } pop{impl_->include_stack};
    return impl_->load_source(src, base_dir, -1, detail::RowMat4::Identity(), CurrentState{});
}

namespace {
// Only regular files are units and images: a name that leads to /dev/zero, a
// FIFO or a terminal would otherwise be read until a limit (or forever).
// Returns empty when `p` is one; otherwise why it is not.
std::string not_a_file_reason(const std::string& p) {
    struct stat st {};
    if (::stat(p.c_str(), &st) != 0) return "missing";
    if (S_ISREG(st.st_mode)) return {};
    return S_ISDIR(st.st_mode) ? "a directory" : "not a regular file";
}
}  // namespace

std::string Session::Impl::resolve(const std::string& name, const std::string& base_dir,
                                   std::vector<std::string>* tried) const {
    // No file has a NUL in its name; the system would see only what precedes it.
    if (name.find('\0') != std::string::npos) {
        if (tried) tried->push_back("no file: a file name cannot hold a NUL byte");
        return {};
    }
    fs::path p(name);
    std::vector<fs::path> candidates;
    if (p.is_absolute())
        candidates.push_back(p);
    else {
        candidates.push_back(fs::path(base_dir) / p);
        for (const auto& d : options.include_dirs) candidates.push_back(fs::path(d) / p);
    }
    for (const auto& c : candidates) {
        std::string s = c.lexically_normal().string();
        const std::string why = not_a_file_reason(s);
        if (why.empty()) return s;
        if (tried) tried->push_back(why == "missing" ? s : s + ": " + why);
    }
    return {};
}

namespace {
bool same_state(const CurrentState& a, const CurrentState& b) {
    if (a.material != b.material || a.texture != b.texture || a.texenv != b.texenv ||
        a.texgen.mode != b.texgen.mode)
        return false;
    const bool planes = a.texgen.mode == TexGenMode::Linear || a.texgen.mode == TexGenMode::Contour;
    return !planes ||
           (a.texgen.s_plane == b.texgen.s_plane && a.texgen.t_plane == b.texgen.t_plane);
}
}  // namespace

std::uint32_t Session::Impl::intern(const CurrentState& s) {
    if (last_state && same_state(last_state->first, s)) return last_state->second;
    const std::uint32_t id = intern_new(s);
    last_state.emplace(s, id);
    return id;
}

std::uint32_t Session::Impl::intern_new(const CurrentState& s) {
    const TexGen& g = s.texgen;
    std::vector<double> key{double(s.material), double(s.texture), double(s.texenv),
                            double(int(g.mode))};
    if (g.mode == TexGenMode::Linear || g.mode == TexGenMode::Contour)
        for (int i = 0; i < 4; ++i) key.insert(key.end(), {g.s_plane[i], g.t_plane[i]});
    auto it = state_ids.find(key);
    if (it != state_ids.end()) return it->second;
    State st;
    st.material = s.material;
    st.texture = s.texture;
    st.texenv = s.texenv;
    st.texgen = g;
    auto id = std::uint32_t(scene.states.size());
    scene.states.push_back(st);
    state_ids.emplace(std::move(key), id);
    return id;
}

std::uint32_t Session::Impl::load_file(const std::string& path, int parent,
                                       const detail::RowMat4& outer, const CurrentState& state,
                                       const detail::SourceText* from, std::size_t at) {
    auto fail = [&](const std::string& message) -> std::uint32_t {
        if (from) throw ParseError(from->diagnostic(Severity::Error, at, message));
        Diagnostic d;
        d.file = path;
        d.message = message;
        throw ParseError(d);
    };
    std::error_code ec;
    std::string canon = fs::weakly_canonical(fs::path(path), ec).string();
    if (ec) canon = path;
    if (std::find(include_stack.begin(), include_stack.end(), canon) != include_stack.end())
        return fail("'" + path + "' includes itself" +
                    // Name the includer as it was opened, like every other path in
                    // a diagnostic (the stack holds canonical, absolute paths).
                    (include_stack.size() > 1 && from ? " (through " + from->name() + ")" : ""));
    if (int(include_stack.size()) >= options.max_include_depth)
        return fail("units nest deeper than " + std::to_string(options.max_include_depth) +
                    " levels");
    std::optional<detail::SourceText> src;
    try {
        src.emplace(detail::SourceText::open(path, options.max_file_bytes));
    } catch (const Error& e) {
        return fail(e.what());
    }
    if (total_bytes + src->size() > options.max_total_bytes)
        return fail("the input exceeds the session's limit of " +
                    std::to_string(options.max_total_bytes) + " bytes");
    total_bytes += src->size();
    include_stack.push_back(canon);
    struct Pop {
        std::vector<std::string>& s;
        ~Pop() { s.pop_back(); }
    } pop{include_stack};
    std::string dir = fs::path(path).parent_path().string();
    return load_source(*src, dir.empty() ? "." : dir, parent, outer, state);
}

std::uint32_t Session::Impl::load_source(detail::SourceText& src, const std::string& base_dir,
                                         int parent, const detail::RowMat4& outer,
                                         const CurrentState& state) {
    src.file_index = std::uint32_t(scene.files.size());
    scene.files.push_back(src.name());
    auto index = std::uint32_t(scene.nodes.size());
    Node node;
    node.name = fs::path(src.name()).stem().string();
    node.file = src.file_index;
    node.parent = parent;
    node.placement = outer.transpose();  // column-vector form
    scene.nodes.push_back(std::move(node));
    if (parent < 0)
        scene.roots.push_back(index);
    else
        scene.nodes[std::size_t(parent)].children.push_back(index);

    detail::Lowerer lowerer(*this, src, base_dir, index, outer, state);
    if (!lowerer.lower_terrain()) detail::parse_commands(src, [&](ast::Command& c) { lowerer(c); });
    lowerer.finish();
    return index;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& libraries,
                 LoadOptions options, Diagnostics* diagnostics) {
    Session s(std::move(options));
    if (diagnostics) {
        s.diagnostics().on_report = diagnostics->on_report;
        s.diagnostics().wants = diagnostics->wants;
        s.diagnostics().on_skipped = diagnostics->on_skipped;
    }
    for (const auto& lib : libraries) s.load(lib);
    s.load(path);
    if (diagnostics)
        for (const auto& d : s.diagnostics().all()) {
            auto keep = diagnostics->on_report;
            diagnostics->on_report = nullptr;
            diagnostics->report(d);
            diagnostics->on_report = keep;
        }
    return std::move(s.scene());
}

}  // namespace gdl
