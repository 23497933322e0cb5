// Memory bandwidth of one core, the roof of the element kernel's roofline
// (doc/benchmarks.md): the STREAM "copy" and "triad" loops (McCalpin 1995)
// on arrays far larger than the caches, best of 10 repetitions. Bytes are
// counted as STREAM counts them (16 per copied value, 24 per triad value;
// the write-allocate traffic of the stores is not counted).
//
//   cmake --build build --target benchmarks
//   build/bench/memory-bandwidth [megabytes per array = 512]

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iostream>
#include <vector>

int
main(int argc, char **argv)
{
  const std::size_t megabytes = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 512;
  if (megabytes == 0)
    {
      std::cerr << "usage: memory-bandwidth [megabytes per array > 0]\n";
      return 2;
    }
  const std::size_t   n = megabytes * 1024 * 1024 / sizeof(double);
  std::vector<double> a(n, 1.), b(n, 2.), c(n, 0.);

  const auto best_seconds = [&](auto &&loop) {
    double best = 1e300;
    for (unsigned int r = 0; r < 10; ++r)
      {
        const auto start = std::chrono::steady_clock::now();
        loop();
        best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
    return best;
  };
  const double copy = best_seconds([&] {
    for (std::size_t i = 0; i < n; ++i)
      c[i] = a[i];
  });
  const double triad = best_seconds([&] {
    for (std::size_t i = 0; i < n; ++i)
      a[i] = b[i] + 3. * c[i];
  });
  // Use the results, so that the loops are not optimised away.
  double check = 0;
  for (std::size_t i = 0; i < n; i += 4096)
    check += a[i];
  std::cout << "Arrays of " << megabytes << " MB, one core, best of 10:\n"
            << "  copy   " << 16. * n / copy / 1e9 << " GB/s\n"
            << "  triad  " << 24. * n / triad / 1e9 << " GB/s\n"
            << "  (checksum " << check << ")\n";
  return 0;
}
