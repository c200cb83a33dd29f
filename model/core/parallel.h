#pragma once

#include <algorithm>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace lpg {

//! Number of worker threads to use for `work` items (at least 1, at most the hardware threads).
inline unsigned workerCount(std::size_t work, unsigned requested = 0) {
    unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    unsigned n = requested ? requested : hw;
    return static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(n, work)));
}

//! Runs fn(i) for i in [0, count) on `threads` threads (interleaved), the calling thread included.
template <class Fn>
void parallelFor(std::size_t count, unsigned threads, Fn&& fn) {
    threads = workerCount(count, threads);
    if (threads <= 1) {
        for (std::size_t i = 0; i < count; ++i)
            fn(i);
        return;
    }
    std::vector<std::thread> pool;
    std::vector<std::exception_ptr> errors(threads);
    auto worker = [&](unsigned w) {
        try {
            for (std::size_t i = w; i < count; i += threads)
                fn(i);
        } catch (...) {
            errors[w] = std::current_exception();
        }
    };
    for (unsigned w = 1; w < threads; ++w)
        pool.emplace_back(worker, w);
    worker(0);
    for (auto& t : pool)
        t.join();
    for (auto& e : errors)
        if (e)
            std::rethrow_exception(e);
}

} // namespace lpg
