#pragma once
// main() of a benchmark binary whose timed loops can also run once, alone, for callgrind:
// `<bench> --loop=<which>` returns run_once(which) (2 and one line on stderr if it throws);
// anything else runs the Google benchmarks. A loop's instruction count does not move with
// the machine's load, as wall time does.

#include <benchmark/benchmark.h>

#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

namespace skidpad::bench {

inline int loop_main(int argc, char** argv, const char* name,
                     int (*run_once)(const std::string& which)) {
  const std::string_view loop = "--loop=";
  if (argc == 2 && std::string_view(argv[1]).starts_with(loop)) try {
      return run_once(argv[1] + loop.size());
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: --loop: %s\n", name, e.what());
      return 2;
    }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace skidpad::bench
