// The process's memory, for progress reports and benchmarks of long runs (Linux /proc and
// getrusage; 0 where the system does not say).
#pragma once

namespace urbanmvs {

// Resident set size now, MiB.
double ResidentMiB();
// The largest resident set size so far, MiB.
double PeakResidentMiB();

}  // namespace urbanmvs
