#include "core/memory.h"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <new>

#if defined(__linux__)
#include <sys/mman.h>
#endif
#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <unistd.h>
#endif

namespace lpg {

namespace {
constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
} // namespace

void adviseHugePages([[maybe_unused]] void* p, [[maybe_unused]] std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const auto begin = (reinterpret_cast<std::uintptr_t>(p) + kHuge - 1) & ~(kHuge - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(p) + bytes) & ~(kHuge - 1);
    if (end > begin)
        madvise(reinterpret_cast<void*>(begin), end - begin,
                MADV_HUGEPAGE); // a hint: ignore errors
#endif
}

void resizeColumn(Eigen::ArrayXd& column, Eigen::Index n) {
    if (column.size() == n)
        return;
    column.resize(n);
    adviseHugePages(column.data(), static_cast<std::size_t>(n) * sizeof(double));
}

PageScratch::~PageScratch() {
    std::free(data_);
}

double* PageScratch::get(std::size_t n) {
    if (n <= capacity_)
        return data_;
    constexpr std::size_t kPage = 4096;
    // Whole pages for the values, then one page that nothing uses.
    const std::size_t bytes = (n * sizeof(double) + kPage - 1) / kPage * kPage + kPage;
    void* p = std::aligned_alloc(kPage, bytes);
    if (!p)
        throw std::bad_alloc();
    std::free(data_);
    data_ = static_cast<double*>(p);
    capacity_ = (bytes - kPage) / sizeof(double);
    std::fill(data_, data_ + capacity_, 0.0);
    return data_;
}

#if defined(__linux__) && defined(__GLIBC__) && defined(MADV_HUGEPAGE) && __GLIBC_PREREQ(2, 33) && \
    !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
void useHugePageHeap(std::size_t reserve) {
    static bool done = false;
    if (done)
        return;
    done = true;
    // Only the main thread's heap (malloc's main arena): other threads keep arenas of their own.
    // Sharing this one would put their small per-thread buffers next to the main thread's,
    // sharing cache lines that both write for every block (measured: ~2 ms slower).
    // Blocks up to 32 MiB from the heap instead of a fresh mmap each (faulted page by page).
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    // Every extension of the heap reserves `reserve` more (and a trim keeps that much).
    mallopt(M_TOP_PAD, static_cast<int>(reserve));

    // The heap ends in malloc's "top" chunk, [brk − its size, brk). A huge page needs a whole
    // 2 MiB page of the advised range that nothing has written yet: malloc writes the header
    // of the new top chunk where an allocation from top ends, so a filler block allocated
    // from top is sized to put that header just below the next 2 MiB boundary B. The
    // extension it causes (brk by ≥ `reserve`) is advised from B on; what is allocated next
    // starts at B. The filler stays allocated (its pages but the first and the last are never
    // touched); it is kept reachable for leak checkers.
    static void* filler = nullptr;
    const auto brk0 = reinterpret_cast<std::uintptr_t>(sbrk(0));
    const std::uintptr_t top = brk0 - mallinfo2().keepcost;
    // At least 128 KiB: larger than any free block a young heap holds, so it comes from top.
    const std::uintptr_t B = (top + (std::uintptr_t{128} << 10) + kHuge - 1) & ~(kHuge - 1);
    // Chunk = request + 8 rounded up to 16 (glibc, 64-bit); the next chunk's header (16 B)
    // then lies just below B.
    filler = std::malloc(B - top - 24);
    const auto brk1 = reinterpret_cast<std::uintptr_t>(sbrk(0));
    if (!filler || brk1 <= brk0)
        return; // not extended from top (another malloc layout): only the hint is lost
    const std::uintptr_t end = brk1 & ~(kHuge - 1);
    if (end > B)
        madvise(reinterpret_cast<void*>(B), end - B, MADV_HUGEPAGE); // a hint: ignore errors
}
#else
void useHugePageHeap(std::size_t) {}
#endif

} // namespace lpg
