#include "test_support.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>

namespace gdl::test {

namespace fs = std::filesystem;

std::string scratch_dir(const std::string& name) {
    // The parts of a suite that CTest runs side by side (gdl_add_test's
    // SPLIT) each get a scratch tree of their own: they clear the same names.
    const char* part = std::getenv("GDL_TEST_PART");
    const std::string root =
        part && *part ? std::string("test-scratch-part") + part : "test-scratch";
    const fs::path dir = fs::path(GDL_BINARY_DIR) / root / name;
    std::error_code ec;
    if (fs::exists(dir)) {  // a failed run may leave directories without permissions
        for (auto it = fs::recursive_directory_iterator(dir, ec);
             !ec && it != fs::recursive_directory_iterator(); it.increment(ec))
            if (!it->is_symlink(ec))  // not through a link: full.glb -> /dev/full
                fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, ec);
        fs::permissions(dir, fs::perms::owner_all, fs::perm_options::add, ec);
    }
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir.string();
}

std::string dem_obj(double x0, double z0, int n, double relief) {
    std::string obj;
    char line[96];
    for (int j = 0; j <= n; ++j)
        for (int i = 0; i <= n; ++i) {
            std::snprintf(line, sizeof line, "v %.3f %.3f %.3f\n", x0 + i,
                          120 + relief * std::sin(i * 0.3) * std::cos(j * 0.25), z0 + j);
            obj += line;
        }
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 1, d = c + 1;
            std::snprintf(line, sizeof line, "f %d %d %d\nf %d %d %d\n", a, c, b, b, c, d);
            obj += line;
        }
    return obj;
}

std::string read_file(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void write_file(const std::string& path, const std::string& text) {
    const fs::path parent = fs::path(path).parent_path();
    if (!parent.empty()) fs::create_directories(parent);
    std::ofstream(path, std::ios::binary) << text;
}

std::vector<std::string> listing(const std::string& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        names.push_back(e.path().lexically_relative(dir).string());
    std::sort(names.begin(), names.end());
    return names;
}

std::string first_line(const std::string& s) { return s.substr(0, s.find('\n')); }

std::string quote(const std::string& s) {
    std::string out = "'";
    for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

RunResult run(const std::string& command) {
    RunResult r;
    std::FILE* p = ::popen((command + " 2>&1").c_str(), "r");
    if (!p) throw std::runtime_error("cannot run " + command);
    char buf[4096];
    for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.output.append(buf, n);
    const int status = ::pclose(p);
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return r;
}

RunResult run_in(const std::string& dir, const std::string& command) {
    return run("cd " + quote(dir) + " && " + command);
}

}  // namespace gdl::test
