#include "phantom/fetal_phantom.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <utility>
#include <variant>

#include "phantom/phantom_grid.h"
#include "phantom/phantom_shapes.h"

// Built in passes over flat grids: draw the tissue map (each solid visits only its bounding box), settle the
// fetus (one component, cavities filled), scatter debris, then render intensities (blurred base values,
// speckle, shadow). All coordinates are scene millimetres; see the header for the scene.
namespace fp {
namespace {

using phantom::Box;
using phantom::Dims;
using phantom::Ellipsoid;
using phantom::RoundCone;
using phantom::Vec3;
using phantom::ellipsoid;

constexpr double kFieldOfViewMm = 150.0;
constexpr uint8_t kFluidBase = 24;
constexpr uint8_t kSoftTissueBase = 158;  // face, ears; trunk, limbs and skull lie within ±25 of it
// Half-way from fluid to soft tissue: where the blurred edge crosses the surface as drawn, which gives the
// best overlap with the truth at every size.
constexpr uint8_t kSuggestedThreshold = (kFluidBase + kSoftTissueBase) / 2;
constexpr int kDebrisCount = 30;

/// How a solid changes the voxels inside it.
enum class Op {
    Draw,    ///< set tissue and base intensity (for the fetus: smooth union with what is there)
    Carve,   ///< fetal tissue becomes fluid (depressions open to the outside; smooth subtraction)
    Hollow,  ///< fetal tissue becomes an enclosed fluid cavity
    Shade,   ///< fetal tissue keeps its tissue but takes this base intensity
};

struct Stroke {
    std::variant<Ellipsoid, RoundCone> solid;
    Op op = Op::Draw;
    PhantomTissue tissue = PhantomTissue::Fetus;
    uint8_t base = 0;
    double blend = 0;  ///< fillet radius in mm where a Draw or Carve stroke meets the fetus drawn before it
};

struct Canvas {
    Dims dims{};
    double spacing = 1.0;
    std::vector<uint8_t> tissue;  // PhantomTissue
    std::vector<uint8_t> base;    // intensity before blur, speckle and shadow

    size_t index(int64_t x, int64_t y, int64_t z) const { return static_cast<size_t>((z * dims[1] + y) * dims[0] + x); }
    Vec3 centre(int64_t x, int64_t y, int64_t z) const
    {
        return {(static_cast<double>(x) + 0.5) * spacing, (static_cast<double>(y) + 0.5) * spacing,
                (static_cast<double>(z) + 0.5) * spacing};
    }
    PhantomTissue at(size_t i) const { return static_cast<PhantomTissue>(tissue[i]); }
};

struct IndexRange {
    int64_t lo[3], hi[3];  // inclusive; empty when lo > hi
};

IndexRange voxelsIn(const Canvas& canvas, const Box& box)
{
    IndexRange range{};
    const double lo[3] = {box.lo.x, box.lo.y, box.lo.z};
    const double hi[3] = {box.hi.x, box.hi.y, box.hi.z};
    for (int a = 0; a < 3; ++a) {
        range.lo[a] = std::max<int64_t>(0, static_cast<int64_t>(std::floor(lo[a] / canvas.spacing - 0.5)));
        range.hi[a] =
            std::min<int64_t>(canvas.dims[a] - 1, static_cast<int64_t>(std::ceil(hi[a] / canvas.spacing - 0.5)));
    }
    return range;
}

// Calls visit(index, centre) for every voxel whose centre lies in the box (and a rim of up to one voxel more).
template <typename Visit>
void forEachVoxel(const Canvas& canvas, const Box& box, Visit&& visit)
{
    const IndexRange r = voxelsIn(canvas, box);
    for (int64_t z = r.lo[2]; z <= r.hi[2]; ++z)
        for (int64_t y = r.lo[1]; y <= r.hi[1]; ++y)
            for (int64_t x = r.lo[0]; x <= r.hi[0]; ++x) visit(canvas.index(x, y, z), canvas.centre(x, y, z));
}

Box inflated(Box box, double margin)
{
    return {box.lo - Vec3{margin, margin, margin}, box.hi + Vec3{margin, margin, margin}};
}

template <typename Solid>
void paint(Canvas& canvas, const Solid& solid, PhantomTissue tissue, uint8_t base)
{
    forEachVoxel(canvas, solid.bounds(), [&](size_t i, Vec3 p) {
        if (!solid.contains(p)) return;
        canvas.tissue[i] = static_cast<uint8_t>(tissue);
        canvas.base[i] = base;
    });
}

// The abdominal and uterine wall above the amniotic cavity (in layers by depth: myometrium, fascia, muscle,
// skin), and the placenta on the far wall. Drawn before the fetus, which never comes within ~10 mm of either.
void paintMaternal(Canvas& canvas)
{
    // The cavity's roof is the lower half of a flat ellipsoid: 8 mm deep mid-field, 10.4 mm at the corners.
    const Vec3 centre{75, 158, 75};
    const double radius_xz = 600, radius_y = 150;
    for (int64_t z = 0; z < canvas.dims[2]; ++z)
        for (int64_t x = 0; x < canvas.dims[0]; ++x) {
            const Vec3 p = canvas.centre(x, 0, z);
            const double q = ((p.x - centre.x) * (p.x - centre.x) + (p.z - centre.z) * (p.z - centre.z)) /
                             (radius_xz * radius_xz);
            const double roof = centre.y - radius_y * std::sqrt(1.0 - q);
            for (int64_t y = 0; y < canvas.dims[1]; ++y) {
                const double depth = roof - canvas.centre(x, y, z).y;  // mm above the roof
                if (depth < 0) break;
                const uint8_t base = depth < 3 ? 132 : depth < 4.5 ? 178 : depth < 8 ? 148 : 168;
                const size_t i = canvas.index(x, y, z);
                canvas.tissue[i] = static_cast<uint8_t>(PhantomTissue::Maternal);
                canvas.base[i] = base;
            }
        }
    paint(canvas, ellipsoid({45, 150, 105}, 55, 21, 48), PhantomTissue::Placenta, 140);
}

// The fetus, in drawing order: limbs first (so the trunk and neck own the shoulders where they overlap),
// then body and head, then the depressions and cavities. Fingers blend little so that they stay apart.
std::vector<Stroke> fetusStrokes(double spacing)
{
    constexpr auto kLimb = PhantomTissue::FetalLimb;
    constexpr auto kBody = PhantomTissue::Fetus;
    constexpr auto kDraw = Op::Draw;
    std::vector<Stroke> s;
    s.reserve(96);  // all of them (fewer than 96), so no push_back reallocates
    const auto cone = [](Vec3 a, double ra, Vec3 b, double rb) { return RoundCone{a, b, ra, rb}; };

    // Left arm: shoulder, elbow out to the side, forearm up to the hand beside the face (palm to the probe).
    s.push_back({cone({100, 88, 46}, 7.5, {118, 66, 32}, 6), kDraw, kLimb, 162, 0});
    s.push_back({cone({118, 66, 32}, 6, {107, 43, 59}, 4.5), kDraw, kLimb, 162, 2});
    s.push_back({ellipsoid({105, 41, 66.5}, 9.5, 3.2, 7), kDraw, kLimb, 162, 2});
    if (spacing <= 1.25) {
        const double base_x[4] = {98.5, 103.5, 108.5, 113.5};
        const double tip_x[4] = {94.5, 101.5, 109, 116.5};
        const double tip_z[4] = {83, 85, 84.5, 81.5};
        for (int f = 0; f < 4; ++f)
            s.push_back({cone({base_x[f], 41, 71}, 2.0, {tip_x[f], 40, tip_z[f]}, 1.7), kDraw, kLimb, 162, 0.6});
    } else {
        s.push_back({ellipsoid({105.5, 40.8, 77}, 9.5, 2.6, 7.5), kDraw, kLimb, 162, 1.5});  // mitten
    }
    s.push_back({cone({98, 42, 64}, 2.0, {92, 39.5, 61}, 1.7), kDraw, kLimb, 162, 1});  // thumb
    // Right arm along the other side of the trunk.
    s.push_back({cone({50, 92, 46}, 7, {40, 98, 24}, 6), kDraw, kLimb, 160, 0});
    s.push_back({cone({40, 98, 24}, 6, {52, 80, 5}, 4.5), kDraw, kLimb, 160, 2});

    // Trunk (leaves through z = 0), neck, cranium with a darker brain, then the face (profile along y(z) at
    // the midline: forehead 45 mm deep, nose tip 32, lips 38-39 with the mouth between, chin 40.5).
    s.push_back({ellipsoid({75, 92, 12}, 30, 26, 46), kDraw, kBody, 156, 4});
    s.push_back({cone({75, 86, 46}, 17, {75, 80, 66}, 15), kDraw, kBody, 156, 6});
    s.push_back({ellipsoid({75, 83, 98}, 31, 38, 36), kDraw, kBody, 180, 5});
    s.push_back({ellipsoid({75, 83, 98}, 27.5, 34.5, 32.5), Op::Shade, kBody, 134, 0});  // brain
    s.push_back({ellipsoid({75, 60, 72}, 20, 15, 17), kDraw, kBody, kSoftTissueBase, 5});  // maxilla and jaw
    s.push_back({ellipsoid({61, 55, 76}, 10, 10, 10), kDraw, kBody, kSoftTissueBase, 4});  // cheeks
    s.push_back({ellipsoid({89, 55, 76}, 10, 10, 10), kDraw, kBody, kSoftTissueBase, 4});
    s.push_back({ellipsoid({75, 47.5, 80}, 9, 6, 8), kDraw, kBody, kSoftTissueBase, 3});  // nose root and maxilla
    s.push_back({cone({75, 51, 91}, 3.5, {75, 36.5, 78}, 4.5), kDraw, kBody, 160, 2.5});  // nose
    s.push_back({ellipsoid({75, 42.5, 75.5}, 7.5, 4, 3.5), kDraw, kBody, 160, 2});  // nostrils
    s.push_back({ellipsoid({75, 42.5, 69.5}, 9, 4.5, 3.4), kDraw, kBody, kSoftTissueBase, 2});  // upper lip
    s.push_back({ellipsoid({75, 43.5, 63.5}, 8, 4.5, 3.2), kDraw, kBody, kSoftTissueBase, 1.5});  // lower lip
    s.push_back({ellipsoid({75, 47, 55.5}, 10, 6.5, 6.5), kDraw, kBody, kSoftTissueBase, 2.5});  // chin
    s.push_back({ellipsoid({44.5, 87, 92}, 3, 6, 8.5), kDraw, kBody, kSoftTissueBase, 1.5});  // ears
    s.push_back({ellipsoid({105.5, 87, 92}, 3, 6, 8.5), kDraw, kBody, kSoftTissueBase, 1.5});
    s.push_back({cone({75, 110, -5}, 4.5, {75, 106, 58}, 4), Op::Shade, kBody, 182, 0});  // spine

    // Eye sockets and the mouth open to the fluid; ventricles and stomach are enclosed.
    s.push_back({ellipsoid({62, 48.5, 88}, 7, 5.5, 4.5), Op::Carve, kBody, 0, 2});
    s.push_back({ellipsoid({88, 48.5, 88}, 7, 5.5, 4.5), Op::Carve, kBody, 0, 2});
    s.push_back({ellipsoid({75, 38.5, 66.5}, 9, 4.5, std::max(1.0, 0.6 * spacing)), Op::Carve, kBody, 0, 0.5});
    s.push_back({ellipsoid({66, 89, 102}, 3.5, 13, 6), Op::Hollow, kBody, 0, 0});  // lateral ventricles
    s.push_back({ellipsoid({84, 89, 102}, 3.5, 13, 6), Op::Hollow, kBody, 0, 0});
    s.push_back({ellipsoid({81, 90, 22}, 9, 7, 10), Op::Hollow, kBody, 0, 0});  // stomach
    return s;
}

// The fetus as one signed-distance field (mm, negative inside): Draw strokes join it by smooth union, Carve
// strokes leave it by smooth subtraction, and each voxel takes tissue and base from the Draw stroke nearest
// it. Shade then re-tints voxels owned by earlier strokes (so the face keeps its tint over the brain) and
// Hollow turns voxels into cavity.
void drawFetus(Canvas& canvas, const std::vector<Stroke>& strokes)
{
    constexpr uint8_t kNoOwner = 255;
    assert(strokes.size() < kNoOwner);
    std::vector<float> field(canvas.tissue.size(), 1e9f);
    std::vector<uint8_t> owner(canvas.tissue.size(), kNoOwner);
    for (size_t k = 0; k < strokes.size(); ++k) {
        const Stroke& stroke = strokes[k];
        if (stroke.op != Op::Draw && stroke.op != Op::Carve) continue;
        std::visit(
            [&](const auto& solid) {
                forEachVoxel(canvas, inflated(solid.bounds(), stroke.blend), [&](size_t i, Vec3 p) {
                    const double d = solid.distance(p);
                    if (stroke.op == Op::Carve) {
                        field[i] = static_cast<float>(phantom::smoothSubtract(field[i], d, stroke.blend));
                        return;
                    }
                    if (d < field[i]) owner[i] = static_cast<uint8_t>(k);
                    field[i] = static_cast<float>(phantom::smoothUnion(field[i], d, stroke.blend));
                });
            },
            stroke.solid);
    }
    for (size_t i = 0; i < field.size(); ++i) {
        if (field[i] > 0.0f) continue;
        canvas.tissue[i] = static_cast<uint8_t>(strokes[owner[i]].tissue);
        canvas.base[i] = strokes[owner[i]].base;
    }
    for (size_t k = 0; k < strokes.size(); ++k) {
        const Stroke& stroke = strokes[k];
        if (stroke.op != Op::Shade && stroke.op != Op::Hollow) continue;
        std::visit(
            [&](const auto& solid) {
                forEachVoxel(canvas, solid.bounds(), [&](size_t i, Vec3 p) {
                    if (field[i] > 0.0f || !solid.contains(p)) return;
                    if (stroke.op == Op::Hollow) {
                        canvas.tissue[i] = static_cast<uint8_t>(PhantomTissue::Cavity);
                        canvas.base[i] = kFluidBase;
                    } else if (owner[i] < k) {
                        canvas.base[i] = stroke.base;
                    }
                });
            },
            stroke.solid);
    }
}

// Keeps the fetus one 6-connected piece (stray bits too thin for this resolution become debris) and makes
// the cavity labels exact: fluid enclosed by the fetus is Cavity, everything else is not. Returns the truth.
std::vector<uint8_t> settleFetus(Canvas& canvas)
{
    std::vector<uint8_t> tissue_voxels(canvas.tissue.size());
    for (size_t i = 0; i < tissue_voxels.size(); ++i)
        tissue_voxels[i] = canvas.at(i) == PhantomTissue::Fetus || canvas.at(i) == PhantomTissue::FetalLimb;
    std::vector<uint8_t> fetus = phantom::largestComponent(tissue_voxels, canvas.dims);
    std::vector<uint8_t>& open = tissue_voxels;  // reused: everything that is not the fetus
    for (size_t i = 0; i < open.size(); ++i) {
        if (open[i] != 0 && fetus[i] == 0) canvas.tissue[i] = static_cast<uint8_t>(PhantomTissue::Debris);
        open[i] = fetus[i] == 0;
    }
    const std::vector<uint8_t> outside = phantom::floodFromBorder(open, canvas.dims);
    for (size_t i = 0; i < fetus.size(); ++i) {
        if (fetus[i] != 0) continue;
        if (outside[i] == 0) {
            fetus[i] = 1;
            canvas.tissue[i] = static_cast<uint8_t>(PhantomTissue::Cavity);
            canvas.base[i] = kFluidBase;
        } else if (canvas.at(i) == PhantomTissue::Cavity) {
            canvas.tissue[i] = static_cast<uint8_t>(PhantomTissue::Fluid);
        }
    }
    return fetus;
}

bool onlyFluidIn(const Canvas& canvas, const Box& box)
{
    const IndexRange r = voxelsIn(canvas, box);
    for (int64_t z = r.lo[2]; z <= r.hi[2]; ++z)
        for (int64_t y = r.lo[1]; y <= r.hi[1]; ++y)
            for (int64_t x = r.lo[0]; x <= r.hi[0]; ++x)
                if (canvas.at(canvas.index(x, y, z)) != PhantomTissue::Fluid) return false;
    return true;
}

// Small bright blobs in the fluid, each with a margin of fluid around it so none touches anything else.
void scatterDebris(Canvas& canvas, uint64_t seed)
{
    phantom::Rng rng(phantom::mix64(seed ^ 0xdeb415deb415ULL));
    const double clearance = std::max(4.0, 3.0 * canvas.spacing);
    int placed = 0;
    for (int attempt = 0; attempt < 40 * kDebrisCount && placed < kDebrisCount; ++attempt) {
        const Vec3 c{rng.uniform(0, kFieldOfViewMm), rng.uniform(0, kFieldOfViewMm), rng.uniform(0, kFieldOfViewMm)};
        const double r = std::max(rng.uniform(0.9, 2.2), 0.8 * canvas.spacing);
        const Ellipsoid blob = ellipsoid(c, r * rng.uniform(0.8, 1.3), r, r * rng.uniform(0.8, 1.3));
        const auto base = static_cast<uint8_t>(rng.uniform(140, 215));
        if (!onlyFluidIn(canvas, inflated(blob.bounds(), clearance))) continue;
        paint(canvas, blob, PhantomTissue::Debris, base);
        ++placed;
    }
}

// Intensities: base values blurred once per axis (the point spread), multiplicative speckle with an additive
// floor, bounded softly, then the acoustic shadow: what lies behind limb tissue along the beam (+y) keeps
// 1 - (limb mm in front) / 24 of its brightness, at least 70 %. The limb itself is not dimmed.
LargeVector<uint8_t> render(const Canvas& canvas, uint64_t seed, const Progress& progress)
{
    std::vector<float> value(canvas.base.begin(), canvas.base.end());
    for (int axis = 0; axis < 3; ++axis) phantom::blurAxis(value, canvas.dims, axis);
    progress.report("phantom", 0.6);
    const std::vector<float> noise = phantom::correlatedNoise(canvas.dims, seed);
    progress.report("phantom", 0.8);

    constexpr float kBound = 2.5f;
    LargeVector<uint8_t> voxels(value.size());  // every voxel is written below
    std::vector<double> limb_mm(static_cast<size_t>(canvas.dims[0]));
    for (int64_t z = 0; z < canvas.dims[2]; ++z) {
        std::fill(limb_mm.begin(), limb_mm.end(), 0.0);
        for (int64_t y = 0; y < canvas.dims[1]; ++y)
            for (int64_t x = 0; x < canvas.dims[0]; ++x) {
                const size_t i = canvas.index(x, y, z);
                float shadow = static_cast<float>(std::max(0.7, 1.0 - limb_mm[x] / 24.0));
                if (canvas.at(i) == PhantomTissue::FetalLimb) {
                    limb_mm[x] += canvas.spacing;
                    shadow = 1.0f;
                }
                const float g = noise[i] / std::sqrt(1.0f + (noise[i] / kBound) * (noise[i] / kBound));  // |g| < 2.5
                const float v = (value[i] + (0.085f * value[i] + 4.0f) * g) * shadow;
                voxels[i] = static_cast<uint8_t>(std::clamp(v + 0.5f, 0.0f, 255.0f));
            }
    }
    return voxels;
}

}  // namespace

Phantom makeFetalPhantom(const PhantomOptions& options, const Progress& progress)
{
    assert(options.size >= 8);
    const int64_t n = options.size;
    const double spacing = kFieldOfViewMm / static_cast<double>(n);

    Canvas canvas;
    canvas.dims = {n, n, n};
    canvas.spacing = spacing;
    canvas.tissue.assign(phantom::cellCount(canvas.dims), static_cast<uint8_t>(PhantomTissue::Fluid));
    canvas.base.assign(canvas.tissue.size(), kFluidBase);

    progress.report("phantom", 0.0);
    paintMaternal(canvas);
    drawFetus(canvas, fetusStrokes(spacing));
    progress.report("phantom", 0.3);
    std::vector<uint8_t> truth = settleFetus(canvas);
    scatterDebris(canvas, options.seed);
    progress.report("phantom", 0.4);

    Phantom result;
    result.volume.dims = canvas.dims;
    result.volume.spacing = {spacing, spacing, spacing};
    result.volume.origin = {spacing / 2, spacing / 2, spacing / 2};
    result.volume.voxels = render(canvas, options.seed, progress);
    int64_t truth_voxels = 0;
    for (uint8_t t : truth) truth_voxels += t;
    result.truth_mask = std::move(truth);
    result.tissue = std::move(canvas.tissue);
    result.truth_volume_mm3 = static_cast<double>(truth_voxels) * spacing * spacing * spacing;
    result.suggested_threshold = kSuggestedThreshold;
    progress.report("phantom", 1.0);
    return result;
}

}  // namespace fp
