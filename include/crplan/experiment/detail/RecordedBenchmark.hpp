#pragma once
// An ompl::tools::Benchmark that runs nothing: it is handed the runs a benchmark's journal recorded,
// so that OMPL's own saveResultsToStream writes the log.
#include <ompl/tools/benchmark/Benchmark.h>

namespace crplan::detail
{
    class RecordedBenchmark : public ompl::tools::Benchmark
    {
    public:
        using ompl::tools::Benchmark::Benchmark;

        /// Takes `experiment` as the benchmark's data, keeping the experiment parameters added so far.
        void setExperiment(CompleteExperiment experiment)
        {
            experiment.parameters = exp_.parameters;
            exp_ = std::move(experiment);
        }
    };
} // namespace crplan::detail
