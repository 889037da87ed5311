// The solvers of dimension 3 behind the run driver's interface (stage/stage_adapter.hpp).
#include "kernel/kernel.hpp"
#include "stage/bubble_stage.hpp"
#include "stage/shock_stage.hpp"
#include "stage/stage_adapter.hpp"

namespace uwx {

template <>
std::unique_ptr<Stage> make_stage_in<3>(const CaseConfig& cfg, MPI_Comm comm) {
  return with_kernel<3>(cfg.kernel, [&](auto k) -> std::unique_ptr<Stage> {
    using K = decltype(k);
    if (cfg.stage == StageKind::shock)
      return std::make_unique<StageAdapter<3, ShockStage<3, K>>>(cfg, comm);
    return std::make_unique<StageAdapter<3, BubbleStage<3, K>>>(cfg, comm);
  });
}

}  // namespace uwx
