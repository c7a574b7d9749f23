// Benchmark files (benchmarks/README.md) as parseBenchmarkConfig reads them, scenes named relative
// to the bundled environments/ (scene: octarm6_pipe.yaml).
#include "FuzzInput.hpp"

#include "crplan/experiment/BenchmarkConfig.hpp"
#include "crplan/scene/DataDirectories.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const std::string environments = crplan::environmentsDir();
    crplan::fuzz::accepts(
        [&] { crplan::parseBenchmarkConfig(crplan::fuzz::text(data, size), "fuzz_benchmark.yaml", environments); });
    return 0;
}
