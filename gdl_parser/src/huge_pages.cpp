#include "gdl/huge_pages.hpp"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#if defined(__linux__) && defined(__GLIBC__)
#include <sys/mman.h>
#include <unistd.h>
#define GDL_CAN_REEXEC 1
#endif

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define GDL_UNDER_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || \
    __has_feature(memory_sanitizer)
#define GDL_UNDER_SANITIZER 1
#endif
#endif

namespace gdl {

#if defined(GDL_CAN_REEXEC) && !defined(GDL_UNDER_SANITIZER)

namespace {

// "always [madvise] never": huge pages are given to a region that asks.
bool huge_pages_on_request() {
    std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string mode;
    std::getline(in, mode);
    return mode.find("[madvise]") != std::string::npos ||
           mode.find("[always]") != std::string::npos;
}

}  // namespace

void use_huge_pages(char** argv) noexcept {
    try {
        const char* tunables = std::getenv("GLIBC_TUNABLES");
        if (argv == nullptr || argv[0] == nullptr ||
            (tunables != nullptr && std::strstr(tunables, "glibc.malloc.hugetlb") != nullptr) ||
            !huge_pages_on_request())
            return;
        std::string value = tunables != nullptr && *tunables != '\0'
                                ? std::string(tunables) + ":glibc.malloc.hugetlb=1"
                                : std::string("glibc.malloc.hugetlb=1");
        if (::setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
        ::execv("/proc/self/exe", argv);
        // Still here: the program could not be run again. Go on as it is,
        // and leave the environment as it was for the programs it starts.
        if (tunables != nullptr)
            ::setenv("GLIBC_TUNABLES", tunables, 1);
        else
            ::unsetenv("GLIBC_TUNABLES");
    } catch (...) {}
}

#else

void use_huge_pages(char**) noexcept {}

#endif

void advise_huge_pages(const void* data, std::size_t bytes) noexcept {
#if defined(GDL_CAN_REEXEC) && defined(MADV_HUGEPAGE)
    constexpr std::size_t kHuge = std::size_t(2) << 20;
    if (data == nullptr || bytes < 2 * kHuge) return;
    const auto begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) / kHuge * kHuge;
    const auto end = (reinterpret_cast<std::uintptr_t>(data) + bytes) / kHuge * kHuge;
    if (end > begin) ::madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
    (void)data;
    (void)bytes;
#endif
}

}  // namespace gdl
