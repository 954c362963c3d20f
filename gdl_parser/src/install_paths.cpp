// Where a program finds its modules and the bundled models (gdl/install_paths.hpp).
#include "gdl/install_paths.hpp"

#include <dlfcn.h>
#include <filesystem>
#include <system_error>
#include <sys/stat.h>

// The build's layout and the install's, from gdl_parser/CMakeLists.txt:
// absolute paths of the source tree, the build tree and its modules; the
// install's directories relative to its bin/ and at the configured prefix.
#if !defined(GDL_SOURCE_DIR) || !defined(GDL_BINARY_DIR) || !defined(GDL_MODULE_DIR) || \
    !defined(GDL_INSTALL_MODULE_DIR) || !defined(GDL_INSTALL_DATA_DIR) ||               \
    !defined(GDL_BIN_TO_MODULE_DIR) || !defined(GDL_BIN_TO_DATA_DIR)
#error "the build's and the install's directories: gdl_parser/CMakeLists.txt"
#endif

namespace gdl {
namespace {

bool under(const std::string& dir, const std::string& root) {
    return dir.size() > root.size() && dir.compare(0, root.size(), root) == 0 &&
           dir[root.size()] == '/';
}

// `dir` (absolute) is in the build tree, as configured or with its links resolved.
bool in_build_tree(const std::string& dir) {
    std::error_code ec;
    const std::string real = std::filesystem::weakly_canonical(GDL_BINARY_DIR, ec).string();
    return under(dir, GDL_BINARY_DIR) || (!ec && under(dir, real));
}

// `path` without "." and ".." steps (none of the install's parts is a link).
std::string normal(const std::string& path) {
    std::string s = std::filesystem::path(path).lexically_normal().string();
    if (s.size() > 1 && s.back() == '/') s.pop_back();
    return s;
}

bool is_file(const std::string& path) {
    struct stat st {};
    return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode);
}

}  // namespace

std::string own_directory() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&own_directory), &info) == 0 || !info.dli_fname) return {};
    std::string file = info.dli_fname;
    // For the program itself the loader gives argv[0], which is a bare name
    // when the shell found the program on PATH: the kernel's link is its file.
    struct stat named {};
    struct stat program {};
    const bool found = ::stat(file.c_str(), &named) == 0;
    if (!found || (::stat("/proc/self/exe", &program) == 0 && named.st_dev == program.st_dev &&
                   named.st_ino == program.st_ino)) {
        std::error_code ec;
        const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
        if (ec) return {};
        file = exe.string();
    }
    std::error_code ec;
    const std::filesystem::path dir = std::filesystem::absolute(file, ec).parent_path();
    return ec ? std::string() : dir.lexically_normal().string();
}

std::vector<std::string> module_directories() {
    const std::string own = own_directory();
    if (own.empty()) return {GDL_INSTALL_MODULE_DIR, GDL_MODULE_DIR};
    // A build's program never takes an installed module, which may be older.
    if (in_build_tree(own)) return {own, GDL_MODULE_DIR};
    return {own, normal(own + "/" + GDL_BIN_TO_MODULE_DIR), GDL_INSTALL_MODULE_DIR, GDL_MODULE_DIR};
}

std::string bundled_data_root() {
    const std::string own = own_directory();
    if (own.empty() || in_build_tree(own)) return GDL_SOURCE_DIR;
    const char* robot = "/models/aquarobot/aquarobot.assembly";
    for (const std::string& root :
         {normal(own + "/" + GDL_BIN_TO_DATA_DIR), std::string(GDL_INSTALL_DATA_DIR)})
        if (is_file(root + robot)) return root;
    return GDL_SOURCE_DIR;
}

}  // namespace gdl
