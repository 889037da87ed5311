// The solvers of dimension 2 behind the run driver's interface (stage/stage_adapter.hpp).
#include "stage/stage_adapter.hpp"

namespace uwx {

template std::unique_ptr<Stage> make_stage_in<2>(const CaseConfig& cfg, MPI_Comm comm);

}  // namespace uwx
