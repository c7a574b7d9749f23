#pragma once
// The bounds on what one input may cost (docs/architecture.md §6): every reader checks its input
// against these before the work starts, so that no file or option makes a command run for hours,
// fill the memory or print a message of megabytes. Over a bound is an InputError naming it.
#include <cstddef>
#include <string>
#include <string_view>

namespace crplan::bounds
{
    /// Samples of one trajectory (`crplan trajectory`) and ticks of one recorded teleoperation input:
    /// 2 h 46 min at 100 Hz, a CSV of about 1 GB for OctArm VI.
    constexpr std::size_t trajectorySamples = 1'000'000;

    /// Sample and control rates (Hz) of trajectories and teleoperation: one sample in 1000 s to one
    /// per microsecond, so that every sample time n/rate is finite and distinct.
    constexpr double lowestRate = 1e-3;
    constexpr double highestRate = 1e6;

    /// Frames of one viewer page, over all its paths (a frame is about 1.5 kB of page for OctArm VI,
    /// so a page of about 30 MB): longer paths are shown decimated (docs/viewer.md §2).
    constexpr std::size_t viewerFrames = 20'000;

    /// Voxels `crplan voxelize` tests (the obstacles' padded bounds at the resolution, summed), each
    /// a signed-distance query: the pipe scene at 0.5 cm tests 2.4e8 in seconds, at 0.1 cm 3e10.
    constexpr std::size_t voxelizedVoxels = 1'000'000'000;
    /// Voxels `crplan voxelize` marks occupied before the map is pruned, each a leaf of about 25
    /// bytes: a map of at most about 1.3 GB while it is built.
    constexpr std::size_t voxelizedOccupied = 50'000'000;

    /// YAML nodes a document may expand to through its aliases, per byte of its text (plus a
    /// kilobyte's worth): an alias may repeat a definition a few times, never "billion laughs".
    constexpr std::size_t yamlNodesPerByte = 16;

    /// Longest line of a CSV input (recorded joystick input, trajectories).
    constexpr std::size_t csvLineBytes = 65'536;

    /// Characters of an input's text a message quotes before cutting it short.
    constexpr std::size_t quotedCharacters = 80;

    /// `text` in single quotes for a message: at most quotedCharacters of it ("…" when cut), and
    /// control characters (a NUL, a tab) written as \xNN so that the message stays one readable line.
    std::string quoted(std::string_view text);
} // namespace crplan::bounds
