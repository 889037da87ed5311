// ShockStage in 2D, for the three kernels.
#include "stage/shock_stage_impl.hpp"

namespace uwx {

template class StageCore<2, ShockStage<2, GaussianKernel<2>>>;
template class ShockStage<2, GaussianKernel<2>>;
template class StageCore<2, ShockStage<2, WendlandC2Kernel<2>>>;
template class ShockStage<2, WendlandC2Kernel<2>>;
template class StageCore<2, ShockStage<2, CubicSplineKernel<2>>>;
template class ShockStage<2, CubicSplineKernel<2>>;

}  // namespace uwx
