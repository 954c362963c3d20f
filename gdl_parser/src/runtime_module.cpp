// Loading the modules (gdl/runtime_module.hpp) with dlopen.
#include "gdl/runtime_module.hpp"

#include "gdl/diagnostics.hpp"
#include "gdl/install_paths.hpp"

#include <dlfcn.h>

#include <map>
#include <mutex>
#include <vector>

namespace gdl {
namespace {

void* open_module(const std::string& name) {
    std::string why;
    for (const std::string& dir : module_directories()) {
        const std::string file = dir + "/" + name;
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
