#pragma once

// Large column buffers. A fresh 8-hour profile is hundreds of MB; touched page by page, the
// first write costs a page fault per 4 KiB (on this kind of VM ~0.9 s for 320 MB). Asking the
// kernel for transparent huge pages (Linux, THP in "madvise" mode) before the first write
// makes that one fault per 2 MiB (~40 ms). Nothing changes where THP is unavailable.

#include <Eigen/Core>

#include <cstddef>

namespace lpg {

//! Advises the kernel to back the whole 2 MiB pages inside [p, p + bytes) with huge pages.
//! A hint only: no effect on small ranges, other systems or when THP is off.
void adviseHugePages(void* p, std::size_t bytes);

//! Resizes `column` to `n` values (contents unspecified, like Eigen's resize) and, for a newly
//! allocated large buffer, advises huge pages before anything is written to it.
void resizeColumn(Eigen::ArrayXd& column, Eigen::Index n);

//! A thread's scratch of doubles on pages of its own: the buffer starts on a 4 KiB page and is
//! followed by an unused page, so no other allocation shares its pages. Why: the summary-only
//! computation sweeps a small per-thread buffer (43 channels × 256 samples) for every block. In
//! a fresh process malloc put the second thread's buffer right behind the first one's, and
//! that thread ran ~30 % slower on the 8-hour shift (a buffer 32 KiB further on: full speed) —
//! most likely the first core's prefetcher running on past the end of its buffer into the
//! other's lines, which that core then has to fetch back for every block. New memory is
//! zero-filled, like a std::vector's (a grown buffer is zero-filled anew).
class PageScratch {
public:
    PageScratch() = default;
    ~PageScratch();
    PageScratch(const PageScratch&) = delete;
    PageScratch& operator=(const PageScratch&) = delete;

    //! At least `n` values; the pointer stays valid until a larger request.
    double* get(std::size_t n);

private:
    double* data_ = nullptr;
    std::size_t capacity_ = 0; //!< values
};

//! For a short-lived process that builds megabytes of small objects at once (lpg-cli run: the
//! schedule's task copies, the summary's per-chunk ledgers): serves the heap from huge pages.
//! A fresh process gets every heap page from the kernel on its first write, one fault per
//! 4 KiB (~10 µs each on a VM; the 8-hour shift's ~3 MB cost ~8 ms of faults). This reserves
//! `reserve` bytes of the main thread's heap in one step on huge pages, and makes blocks below
//! 32 MiB come from the heap instead of a fresh mapping each. Call once, early. Only with
//! glibc's malloc on Linux (a no-op elsewhere and under the sanitizers' allocators); the
//! reserve is address space only until it is written.
void useHugePageHeap(std::size_t reserve = std::size_t{64} << 20);

} // namespace lpg
