// A running OpenFOAM case's restartable state: its latest complete written
// time, packed as a gzip-compressed tar of what a restart needs, and
// unpacked into a fresh case directory of the same plan, so that a solver
// started there (startFrom latestTime, as every seaprop controlDict says)
// continues from that time. The worker's checkpoints of openfoam runs
// (worker/openfoam_backend.h) are these archives.
//
// The archive holds constant/ (with the mesh: blockMesh and decomposePar
// need not run again), the time directory (with uniform/, the time state),
// processor*/constant and processor*/<time> when decomposed, and
// postProcessing/ (the plugin's per-step files so far). Not system/: the
// fresh case has it from the same plan, and the running case's controlDict
// may say stopAt writeNow (how a stopped solver was stopped). Times are the
// directory names OpenFOAM wrote, kept as text.
//
// tar and gzip (Debian's essential packages) do the packing, as child
// processes.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "engine/common/status.h"

namespace seaprop {

struct WrittenTime {
  std::string name;  // the directory name, e.g. "0.25"
  double time_s = 0;
};

// The latest time directory after 0 that the case (every processor*/ when
// ranks > 1) has, or nullopt.
std::optional<WrittenTime> latest_written_time(const std::filesystem::path& case_directory, int ranks);

// The archive of `time` of the case (see above). Unavailable when tar fails.
Result<std::string> pack_case_state(const std::filesystem::path& case_directory, const WrittenTime& time, int ranks);

// Unpacks an archive of pack_case_state() into `case_directory` (a case
// written from the same plan), replacing what it holds of the same names.
Status unpack_case_state(const std::filesystem::path& case_directory, const std::string& archive);

}  // namespace seaprop
