// ShockStage in 1D, for the three kernels.
#include "stage/shock_stage_impl.hpp"

namespace uwx {

template class StageCore<1, ShockStage<1, GaussianKernel<1>>>;
template class ShockStage<1, GaussianKernel<1>>;
template class StageCore<1, ShockStage<1, WendlandC2Kernel<1>>>;
template class ShockStage<1, WendlandC2Kernel<1>>;
template class StageCore<1, ShockStage<1, CubicSplineKernel<1>>>;
template class ShockStage<1, CubicSplineKernel<1>>;

}  // namespace uwx
