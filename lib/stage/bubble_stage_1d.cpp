// BubbleStage in 1D, for the three kernels.
#include "stage/bubble_stage_impl.hpp"

namespace uwx {

template class StageCore<1, BubbleStage<1, GaussianKernel<1>>>;
template class BubbleStage<1, GaussianKernel<1>>;
template class StageCore<1, BubbleStage<1, WendlandC2Kernel<1>>>;
template class BubbleStage<1, WendlandC2Kernel<1>>;
template class StageCore<1, BubbleStage<1, CubicSplineKernel<1>>>;
template class BubbleStage<1, CubicSplineKernel<1>>;

}  // namespace uwx
