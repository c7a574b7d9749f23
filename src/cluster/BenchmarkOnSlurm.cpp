#include "crplan/cluster/BenchmarkOnSlurm.hpp"

#include "crplan/cluster/JournalProgress.hpp"
#include "crplan/core/Error.hpp"
#include "crplan/experiment/BenchmarkRun.hpp"
#include "crplan/io/OutputDirectory.hpp"

#include <filesystem>

namespace crplan
{
    bool runBenchmarkOnSlurm(const std::string &configFile, const std::string &out, const SlurmOptions &options)
    {
        namespace fs = std::filesystem;
        const BenchmarkConfig config = loadBenchmarkConfig(configFile);
        if (options.shards > totalRuns(config))
            throw InputError("--shards " + std::to_string(options.shards) + ": " + config.file + " has only " +
                             std::to_string(totalRuns(config)) + " run(s) per planner");
        io::makeOutputDirectory(out, "--out");
        SlurmWork work;
        work.name = config.name;
        work.dir = fs::canonical(out);
        work.command = {runningExecutable(), "benchmark", fs::canonical(configFile).string(), "--out",
                        work.dir.string()};
        work.shardOptions = {"--resume"};
        work.runs = std::size_t(totalRuns(config)) * config.planners.size();
        work.progress = [config, dir = work.dir](unsigned shard, unsigned shards) {
            return journalProgress((dir / (outputStem(config, {shard, shards}) + ".journal")).string());
        };
        return runOnSlurm(work, options);
    }
} // namespace crplan
