#pragma once

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace lpg {

//! Number of worker threads to use for `work` items (at least 1, at most the hardware threads).
inline unsigned workerCount(std::size_t work, unsigned requested = 0) {
    unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    unsigned n = requested ? requested : hw;
    return static_cast<unsigned>(std::max<std::size_t>(1, std::min<std::size_t>(n, work)));
}

//! A fixed set of threads (the caller plus threads−1 workers) that run parallel loops one
//! after another without starting threads each time.
class ThreadPool {
public:
    explicit ThreadPool(unsigned threads)
        : threads_(std::max(1u, threads)) {
        for (unsigned w = 1; w < threads_; ++w)
            workers_.emplace_back([this, w] { workerLoop(w); });
    }
    ~ThreadPool() {
        {
            std::lock_guard lock(mutex_);
            stop_ = true;
            ++generation_;
        }
        wake_.notify_all();
        for (auto& t : workers_)
            t.join();
    }
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    unsigned size() const { return threads_; }

    //! Runs fn(i) for every i in [0, count); items are taken dynamically. Rethrows the first
    //! exception after all items have finished.
    void run(std::size_t count, const std::function<void(std::size_t)>& fn) {
        if (count == 0)
            return;
        if (threads_ == 1 || count == 1) {
            for (std::size_t i = 0; i < count; ++i)
                fn(i);
            return;
        }
        {
            std::lock_guard lock(mutex_);
            job_ = &fn;
            count_ = count;
            next_.store(0);
            active_ = threads_;
            error_ = nullptr;
            ++generation_;
        }
        wake_.notify_all();
        work();
        std::unique_lock lock(mutex_);
        done_.wait(lock, [this] { return active_ == 0; });
        job_ = nullptr;
        if (error_)
            std::rethrow_exception(error_);
    }

private:
    void work() {
        for (std::size_t i = next_.fetch_add(1); i < count_; i = next_.fetch_add(1)) {
            try {
                (*job_)(i);
            } catch (...) {
                std::lock_guard lock(mutex_);
                if (!error_)
                    error_ = std::current_exception();
            }
        }
        std::lock_guard lock(mutex_);
        if (--active_ == 0)
            done_.notify_all();
    }

    void workerLoop(unsigned) {
        std::size_t seen = 0;
        while (true) {
            {
                std::unique_lock lock(mutex_);
                wake_.wait(lock, [&] { return generation_ != seen; });
                seen = generation_;
                if (stop_)
                    return;
            }
            work();
        }
    }

    unsigned threads_;
    std::vector<std::thread> workers_;
    std::mutex mutex_;
    std::condition_variable wake_, done_;
    const std::function<void(std::size_t)>* job_ = nullptr;
    std::size_t count_ = 0;
    std::atomic<std::size_t> next_{0};
    unsigned active_ = 0;
    std::size_t generation_ = 0;
    bool stop_ = false;
    std::exception_ptr error_;
};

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
