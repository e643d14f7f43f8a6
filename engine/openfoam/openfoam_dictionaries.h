// The OpenFOAM v1912 case of a plan, as text files: mesh (blockMesh), the
// actuatorDiskPropeller fvOption, solver control, schemes and solvers after
// the thesis's chapter 2 settings (PIMPLE with 2 outer correctors, PBiCGStab
// + DIC for the pressure, symmetric Gauss–Seidel for U, k and ω, k-ω SST),
// the function objects of the momentum balance, and an Allrun script that
// repeats what `seaprop run --backend openfoam` ran. Pure: nothing here runs
// OpenFOAM or touches the disk except write_case_files().
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "engine/common/status.h"
#include "engine/openfoam/openfoam_case_plan.h"

namespace seaprop {

struct CaseFile {
  std::string path;  // relative to the case directory, e.g. "system/controlDict"
  std::string text;
};

std::vector<CaseFile> openfoam_case_files(const OpenFoamCasePlan& plan);

// The decomposition into `ranks` subdomains for the hierarchical method:
// counts along x, y, z whose product is `ranks`, each prime factor given to
// the direction with the most cells per current subdomain.
std::array<int, 3> hierarchical_split(int ranks, const BoxMesh& box);

// Writes every file under `directory` (created), replacing what is there.
Status write_case_files(const std::filesystem::path& directory, const std::vector<CaseFile>& files);

// The solver the plan's case runs (controlDict's application).
const char* openfoam_solver(const OpenFoamCasePlan& plan);

// The plugin's fvOptions entry for the plan's disk (at plan.disk_origin_m,
// axis −x) and its open-water table file (constant/openWaterTable).
std::string disk_fv_option(const OpenFoamCasePlan& plan);
std::string open_water_table(const OpenFoamCasePlan& plan);

// The case's Allrun: `preparation_tools` in order (blockMesh, setFields...),
// decomposePar when ranks > 1, then the solver (mpirun -np ranks -parallel).
std::string allrun_script(const OpenFoamCasePlan& plan, const std::vector<std::string>& preparation_tools);

}  // namespace seaprop
