// BubbleStage in 3D, for the three kernels.
#include "stage/bubble_stage_impl.hpp"

namespace uwx {

template class StageCore<3, BubbleStage<3, GaussianKernel<3>>>;
template class BubbleStage<3, GaussianKernel<3>>;
template class StageCore<3, BubbleStage<3, WendlandC2Kernel<3>>>;
template class BubbleStage<3, WendlandC2Kernel<3>>;
template class StageCore<3, BubbleStage<3, CubicSplineKernel<3>>>;
template class BubbleStage<3, CubicSplineKernel<3>>;

}  // namespace uwx
