#include "command.h"

namespace urbanmvs::cli {

// One declaration and one table row per command; each lives in <name>_command.cc.
int RunInfo(int argc, char** argv);
int RunSimulate(int argc, char** argv);
int RunEval(int argc, char** argv);
int RunDepth(int argc, char** argv);
int RunSeedStudy(int argc, char** argv);
int RunReconstruct(int argc, char** argv);
int RunAblation(int argc, char** argv);
#ifdef URBANMVS_CLI_WITH_EXPORT
int RunExport(int argc, char** argv);
#endif
#ifdef URBANMVS_CLI_WITH_CALIB
int RunCalib(int argc, char** argv);
#endif
#ifdef URBANMVS_CLI_WITH_VIEW
int RunView(int argc, char** argv);
#endif

const std::vector<Command>& Commands() {
  static const std::vector<Command> commands = {
      {"info", "frames, intrinsics, baselines and LiDAR coverage of a dataset", RunInfo},
      {"simulate", "render the synthetic street with exact ground truth (KITTI layout)",
       RunSimulate},
      {"eval", "depth metrics of predicted depth maps against ground truth (docs/PROTOCOL.md)",
       RunEval},
      {"reconstruct",
       "dense 3D map: seeds, PatchMatch, refiner, fusion, tiles (default: synthetic street)",
       RunReconstruct},
      {"depth", "PatchMatch depth and normal maps of a dataset's frames", RunDepth},
      {"ablation", "the paper's ablation table (MS, KP, GC, Ref) against LiDAR ground truth",
       RunAblation},
#ifdef URBANMVS_CLI_WITH_EXPORT
      {"export", "export a tile map as PCD/PLY/LAS tiles with Autoware metadata", RunExport},
#endif
#ifdef URBANMVS_CLI_WITH_CALIB
      {"calib", "refine or check the LiDAR-camera extrinsic from a drive's images (Ceres)",
       RunCalib},
#endif
      {"seed-study", "RMSE vs number of seeds per provider, scored on held-out LiDAR (CSV + plot)",
       RunSeedStudy},
#ifdef URBANMVS_CLI_WITH_VIEW
      {"view", "a local web page of a map folder: tiles, trajectory, previews, seed study",
       RunView},
#endif
  };
  return commands;
}

}  // namespace urbanmvs::cli
