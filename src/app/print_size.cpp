#include "app/print_size.h"

#include <algorithm>
#include <cassert>

namespace fp::app {

std::optional<std::array<double, 3>> modelSizeMm(const fp::BinaryMask& mask, const std::array<double, 3>& spacing)
{
    const std::optional<fp::CropBox> box = fp::maskBoundingBox(mask);
    if (!box) return std::nullopt;
    std::array<double, 3> size{};
    for (size_t a = 0; a < 3; ++a) size[a] = static_cast<double>(box->last[a] - box->first[a] + 1) * spacing[a];
    return size;
}

double printScale(const PrintSize& size, const std::array<double, 3>& model_mm)
{
    switch (size.mode) {
    case PrintSize::Mode::ScanSize: return 1.0;
    case PrintSize::Mode::Percent: return size.value / 100.0;
    case PrintSize::Mode::LongestSideMm: {
        const double longest = *std::max_element(model_mm.begin(), model_mm.end());
        assert(longest > 0.0);
        return size.value / longest;
    }
    }
    return 1.0;
}

}  // namespace fp::app
