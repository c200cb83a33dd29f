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

} // namespace lpg
