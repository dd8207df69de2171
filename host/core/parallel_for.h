#pragma once
// body(i) for i in [0, n) on up to `threads` threads (0: one per hardware thread), in chunks
// taken in turn by an atomic counter. For loops whose iterations write disjoint outputs: the
// result is the same on any thread count, only the order of the calls differs.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace fg {

template <class F> void parallel_for(std::size_t n, F&& body, unsigned threads = 0, std::size_t chunk = 256) {
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    chunk = std::max<std::size_t>(chunk, 1);
    threads = static_cast<unsigned>(std::min<std::size_t>(threads, (n + chunk - 1) / chunk));
    std::atomic<std::size_t> next{0};
    std::exception_ptr error;
    std::mutex error_lock;
    auto work = [&] {
        try {
            for (std::size_t a; (a = next.fetch_add(chunk)) < n;)
                for (std::size_t i = a; i < std::min(n, a + chunk); ++i) body(i);
        } catch (...) { // rethrown on the calling thread; the others stop at their next chunk
            std::lock_guard<std::mutex> g(error_lock);
            if (!error) error = std::current_exception();
            next = n;
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
    if (error) std::rethrow_exception(error);
}

} // namespace fg
