#pragma once
// body(i) for i in [0, n) on `threads` host threads (0: all), in chunks taken in turn: for
// per-item work whose results go to slots fixed before any thread runs, so the bits do not
// depend on the thread count.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace fg::scene {

template <class F> void parallel_for(std::size_t n, unsigned threads, F&& body) {
    constexpr std::size_t kChunk = 256;
    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t a; (a = next.fetch_add(kChunk)) < n;)
            for (std::size_t i = a; i < std::min(n, a + kChunk); ++i) body(i);
    };
    threads = static_cast<unsigned>(std::min<std::size_t>(threads, (n + kChunk - 1) / kChunk));
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
}

} // namespace fg::scene
