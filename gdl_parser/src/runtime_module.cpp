// Loading the build's modules (gdl/runtime_module.hpp) with dlopen.
#include "gdl/runtime_module.hpp"

#include "gdl/diagnostics.hpp"

#include <dlfcn.h>

#include <map>
#include <mutex>
#include <vector>

#ifndef GDL_MODULE_DIR
#error "GDL_MODULE_DIR: the build's modules directory (gdl_parser/CMakeLists.txt)"
#endif

namespace gdl {
namespace {

// The directory of the file this code was linked into: the program, or the
// Python extension. A program copied elsewhere finds its modules copied beside it.
std::string own_directory() {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&own_directory), &info) == 0 || !info.dli_fname) return {};
    const std::string file = info.dli_fname;
    const std::size_t slash = file.rfind('/');
    return slash == std::string::npos ? std::string(".") : file.substr(0, slash);
}

void* open_module(const std::string& name) {
    std::vector<std::string> places;
    const std::string own = own_directory();
    if (!own.empty()) places.push_back(own + "/" + name);
    places.push_back(std::string(GDL_MODULE_DIR) + "/" + name);
    std::string why;
    for (const std::string& file : places) {
        // RTLD_LOCAL: the module's libraries stay out of the program's symbol lookup.
        if (void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL)) return handle;
        const char* error = dlerror();
        why += "\n  " + (error ? std::string(error) : file + ": not loaded");
    }
    throw Error("cannot load the module " + name + ":" + why);
}

}  // namespace

void* runtime_module_symbol(const std::string& name, const char* symbol) {
    static std::mutex mutex;
    static std::map<std::string, void*> loaded;  // never closed: static objects live on
    const std::lock_guard<std::mutex> lock(mutex);
    void*& handle = loaded[name];
    if (!handle) {
        try {
            handle = open_module(name);
        } catch (...) {
            loaded.erase(name);
            throw;
        }
    }
    dlerror();
    void* address = dlsym(handle, symbol);
    if (!address) {
        const char* error = dlerror();
        throw Error("the module " + name + " has no " + symbol +
                    (error ? std::string(": ") + error : std::string()));
    }
    return address;
}

}  // namespace gdl
