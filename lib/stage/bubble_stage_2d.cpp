// BubbleStage in 2D, for the three kernels.
#include "stage/bubble_stage_impl.hpp"

namespace uwx {

template class StageCore<2, BubbleStage<2, GaussianKernel<2>>>;
template class BubbleStage<2, GaussianKernel<2>>;
template class StageCore<2, BubbleStage<2, WendlandC2Kernel<2>>>;
template class BubbleStage<2, WendlandC2Kernel<2>>;
template class StageCore<2, BubbleStage<2, CubicSplineKernel<2>>>;
template class BubbleStage<2, CubicSplineKernel<2>>;

}  // namespace uwx
