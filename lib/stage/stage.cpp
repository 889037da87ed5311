#include "stage/stage.hpp"

#include "stage/stage_adapter.hpp"

namespace uwx {

std::unique_ptr<Stage> make_stage(const CaseConfig& cfg, MPI_Comm comm) {
  switch (cfg.dimension) {
    case 1:
      return make_stage_in<1>(cfg, comm);
    case 3:
      return make_stage_in<3>(cfg, comm);
    default:
      return make_stage_in<2>(cfg, comm);
  }
}

}  // namespace uwx
