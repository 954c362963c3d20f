// Large models make the tools allocate hundreds of megabytes that are written
// once, front to back. With 4 KiB pages a third of a 2M-triangle conversion is
// the kernel faulting those pages in one by one; glibc can back its large
// blocks with transparent huge pages instead (its tunable
// glibc.malloc.hugetlb=1, which madvises them), but only reads the tunable
// from the environment when the program starts.
#pragma once

#include <cstddef>

namespace gdl {

// Call first in main(). On Linux with glibc, when transparent huge pages can
// be had on request ("madvise" or "always" in
// /sys/kernel/mm/transparent_hugepage/enabled) and the environment does not
// already choose (GLIBC_TUNABLES naming glibc.malloc.hugetlb, so a user's
// glibc.malloc.hugetlb=0 turns this off), runs the program again, once, with
// glibc.malloc.hugetlb=1 added to GLIBC_TUNABLES: same arguments, same
// output. Returns without doing anything elsewhere, under a sanitizer, or
// when the program cannot be executed again.
void use_huge_pages(char** argv) noexcept;

// Asks for transparent huge pages for the whole 2 MiB pages within
// [data, data + bytes) (madvise MADV_HUGEPAGE) when that is 4 MiB or more:
// what glibc.malloc.hugetlb=1 does for a large block, for one block, without
// starting the program again (which costs a program of many libraries 10 to
// 15 ms of loading them). Does nothing elsewhere or where it cannot.
void advise_huge_pages(const void* data, std::size_t bytes) noexcept;

}  // namespace gdl
