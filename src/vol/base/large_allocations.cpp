// Large blocks on transparent huge pages, for the executables (the object library vol_large_allocations;
// not a part of vol_base: a library does not choose its program's allocator). operator new gives a block
// of 8 MiB or more 2 MiB-aligned and advised MADV_HUGEPAGE, so that it is faulted in 2 MiB at a time (the
// kernel's default, Debian's included, is to give huge pages only where advised). Otherwise a table or
// glyph array of 10^6 records is touched for the first time 4 KiB at a time: on a virtual machine, where a
// fault costs microseconds, that was most of the time spent making those arrays (the bench's first frame
// of 10^6 glyphs 1.7-2.1 s -> 1.1 s). Every block is freed by free().
// Left out under AddressSanitizer, whose own operator new checks new/delete pairs.
#if !defined(__SANITIZE_ADDRESS__)
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>
#include <new>

namespace {

constexpr std::size_t kHugePage = std::size_t{2} << 20;
constexpr std::size_t kLarge = std::size_t{8} << 20;

void* allocate(std::size_t n) {
    for (;;) {
        if (n >= kLarge) {
            if (n > SIZE_MAX - kHugePage) throw std::bad_alloc();  // (rounded up it would wrap to a tiny block)
            const std::size_t rounded = (n + kHugePage - 1) / kHugePage * kHugePage;
            if (void* p = std::aligned_alloc(kHugePage, rounded)) {
                ::madvise(p, rounded, MADV_HUGEPAGE);  // advice: where it is refused the block is an ordinary one
                return p;
            }
        } else if (void* p = std::malloc(n ? n : 1)) {
            return p;
        }
        std::new_handler handler = std::get_new_handler();
        if (!handler) throw std::bad_alloc();
        handler();
    }
}

}  // namespace

void* operator new(std::size_t n) { return allocate(n); }
void* operator new[](std::size_t n) { return allocate(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

#endif  // !__SANITIZE_ADDRESS__
