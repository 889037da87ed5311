// ShockStage in 3D, for the three kernels.
#include "stage/shock_stage_impl.hpp"

namespace uwx {

template class StageCore<3, ShockStage<3, GaussianKernel<3>>>;
template class ShockStage<3, GaussianKernel<3>>;
template class StageCore<3, ShockStage<3, WendlandC2Kernel<3>>>;
template class ShockStage<3, WendlandC2Kernel<3>>;
template class StageCore<3, ShockStage<3, CubicSplineKernel<3>>>;
template class ShockStage<3, CubicSplineKernel<3>>;

}  // namespace uwx
