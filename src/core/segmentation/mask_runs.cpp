#include "core/segmentation/mask_runs.h"

#include <algorithm>
#include <bit>
#include <cassert>
#include <cstring>
#include <mutex>

#include "core/huge_page_allocator.h"
#include "core/parallel_for.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace fp::runs {
namespace {

// The neighbours of row (y, z) in an earlier row (y + dy, z + dz): voxels x there join x + dx_min .. x + dx_max.
struct RowLink {
    int dy, dz, dx_min, dx_max;
};

bool isNeighbour(Connectivity connectivity, int dx, int dy, int dz)
{
    const int nonzero = (dx != 0) + (dy != 0) + (dz != 0);
    if (nonzero == 0) return false;
    switch (connectivity) {
    case Connectivity::Six: return nonzero == 1;
    case Connectivity::Eighteen: return nonzero <= 2;
    case Connectivity::TwentySix: return true;
    case Connectivity::Tetrahedral14:
        // Edges of the six-tetrahedra split: all non-zero components share one sign.
        return (dx >= 0 && dy >= 0 && dz >= 0) || (dx <= 0 && dy <= 0 && dz <= 0);
    }
    return false;
}

// Union is symmetric, so each row is joined only to the rows before it (lower z, or same z and lower y).
std::vector<RowLink> previousRowLinks(Connectivity connectivity)
{
    std::vector<RowLink> links;
    for (int dz = -1; dz <= 0; ++dz)
        for (int dy = -1; dy <= 1; ++dy) {
            if (dz == 0 && dy >= 0) continue;
            int lo = 2;
            int hi = -2;
            for (int dx = -1; dx <= 1; ++dx)
                if (isNeighbour(connectivity, dx, dy, dz)) {
                    lo = std::min(lo, dx);
                    hi = std::max(hi, dx);
                }
            if (lo <= hi) links.push_back({dy, dz, lo, hi});
        }
    return links;
}

// Union-find whose root is always the smallest index of its set (parent[i] <= i), so a set's root is its
// first run and one forward sweep flattens and numbers the sets in order.
uint32_t findRoot(uint32_t* parent, uint32_t i)
{
    while (parent[i] != i) {
        parent[i] = parent[parent[i]];
        i = parent[i];
    }
    return i;
}

void unite(uint32_t* parent, uint32_t a, uint32_t b)
{
    a = findRoot(parent, a);
    b = findRoot(parent, b);
    if (a < b) parent[b] = a;
    else if (b < a) parent[a] = b;
}

// Unites runs [a, a_end) of one row with the runs [b, b_end) of a neighbouring row under the link's dx range.
void uniteRows(const Run* runs, uint32_t* parent, uint32_t a, uint32_t a_end, uint32_t b, uint32_t b_end,
               const RowLink& link)
{
    for (; a < a_end; ++a) {
        const int64_t lo = int64_t{runs[a].begin} + link.dx_min;
        const int64_t hi = int64_t{runs[a].end} - 1 + link.dx_max;
        while (b < b_end && int64_t{runs[b].end} - 1 < lo) ++b;
        for (uint32_t k = b; k < b_end && int64_t{runs[k].begin} <= hi; ++k) unite(parent, a, k);
    }
}

void appendRowRuns(const uint8_t* row, int64_t nx, uint8_t threshold, std::vector<Run>& out)
{
    uint64_t carry = 0;  // the previous word's last voxel
    uint32_t start = 0;
    bool open = false;
    auto consume = [&](uint64_t bits, int64_t base) {
        uint64_t edges = bits ^ ((bits << 1) | carry);
        carry = bits >> 63;
        while (edges != 0) {
            const auto at = static_cast<uint32_t>(base + std::countr_zero(edges));
            edges &= edges - 1;
            if (open) out.push_back({start, at});
            else start = at;
            open = !open;
        }
    };
    int64_t x = 0;
    for (; x + 64 <= nx; x += 64) consume(atLeastBits64(row + x, threshold), x);
    if (x < nx) {
        uint8_t tail[64] = {};
        std::memcpy(tail, row + x, static_cast<size_t>(nx - x));
        consume(atLeastBits64(tail, threshold) & ((uint64_t{1} << (nx - x)) - 1), x);
    }
    if (open) out.push_back({start, static_cast<uint32_t>(nx)});
}

// The runs and union-find forest of a z slab, indexed locally (0 = the slab's first run).
struct Slab {
    int64_t z_begin = 0;
    int64_t z_end = 0;
    std::vector<Run> runs;
    std::vector<uint32_t> parent;
};

// Pass 1 (per slab, in parallel): append each row's runs and unite them with the earlier rows of the slab.
// row_start[r + 1] receives row r's end, local to the slab.
template <typename RowSource>
void labelSlab(const RowSource& source, int64_t ny, const std::vector<RowLink>& links, Slab& slab,
               std::vector<uint32_t>& row_start, const Progress& progress)
{
    const int64_t first_row = slab.z_begin * ny;
    auto local_start = [&](int64_t r) { return r == first_row ? uint32_t{0} : row_start[static_cast<size_t>(r)]; };
    for (int64_t z = slab.z_begin; z < slab.z_end; ++z) {
        if (progress.cancelled()) return;
        for (int64_t y = 0; y < ny; ++y) {
            const int64_t r = z * ny + y;
            const auto a = static_cast<uint32_t>(slab.runs.size());
            source(y, z, slab.runs);
            const auto a_end = static_cast<uint32_t>(slab.runs.size());
            row_start[static_cast<size_t>(r + 1)] = a_end;
            for (uint32_t i = a; i < a_end; ++i) slab.parent.push_back(i);
            if (a == a_end) continue;
            for (const RowLink& link : links) {
                const int64_t yy = y + link.dy;
                const int64_t zz = z + link.dz;
                if (yy < 0 || yy >= ny || zz < slab.z_begin) continue;
                const int64_t rr = zz * ny + yy;
                uniteRows(slab.runs.data(), slab.parent.data(), a, a_end, local_start(rr),
                          row_start[static_cast<size_t>(rr + 1)], link);
            }
        }
    }
}

// Pass 1 on all cores over z slabs, then the slabs concatenated and united across their borders.
// Returns the runs and a forest whose roots are each set's first run.
template <typename RowSource>
std::pair<MaskRuns, std::vector<uint32_t>> uniteAll(std::array<int64_t, 3> dims, const RowSource& source,
                                                     const std::vector<RowLink>& links, const Progress& progress)
{
    MaskRuns result;
    result.dims = dims;
    const int64_t ny = dims[1];
    assignResident(result.row_start, static_cast<size_t>(result.rowCount() + 1), 0u);
    std::vector<Slab> slabs;
    std::mutex slabs_mutex;
    // A slab of at least 8 slices keeps the serial border merge small against the slabs' own work. Slabs are taken
    // first come, first served (parallelForPieces): the voxels above the threshold are not spread evenly over z.
    parallelForPieces(
        dims[2],
        [&](int64_t z_begin, int64_t z_end) {
            Slab slab;
            slab.z_begin = z_begin;
            slab.z_end = z_end;
            labelSlab(source, ny, links, slab, result.row_start, progress);
            const std::lock_guard lock(slabs_mutex);
            slabs.push_back(std::move(slab));
        },
        8);
    std::sort(slabs.begin(), slabs.end(), [](const Slab& a, const Slab& b) { return a.z_begin < b.z_begin; });
    std::vector<uint32_t> parent;
    if (progress.cancelled()) return {std::move(result), std::move(parent)};
    size_t total = 0;
    for (const Slab& slab : slabs) total += slab.runs.size();
    assert(total < size_t{UINT32_MAX});
    assignResident(result.runs, total, Run{});
    assignResident(parent, total, 0u);
    uint32_t offset = 0;
    std::vector<int64_t> borders;  // the first slice of every slab but the first
    for (Slab& slab : slabs) {
        if (slab.z_begin > 0) borders.push_back(slab.z_begin);
        std::copy(slab.runs.begin(), slab.runs.end(), result.runs.begin() + offset);
        for (size_t i = 0; i < slab.parent.size(); ++i) parent[offset + i] = slab.parent[i] + offset;
        for (int64_t r = slab.z_begin * ny; r < slab.z_end * ny; ++r) result.row_start[static_cast<size_t>(r + 1)] += offset;
        offset += static_cast<uint32_t>(slab.runs.size());
        slab = Slab{};
    }
    for (const int64_t z : borders) {
        for (int64_t y = 0; y < ny; ++y) {
            const auto r = static_cast<size_t>(z * ny + y);
            for (const RowLink& link : links) {
                const int64_t yy = y + link.dy;
                if (link.dz != -1 || yy < 0 || yy >= ny) continue;
                const auto rr = static_cast<size_t>((z - 1) * ny + yy);
                uniteRows(result.runs.data(), parent.data(), result.row_start[r], result.row_start[r + 1],
                          result.row_start[rr], result.row_start[rr + 1], link);
            }
        }
    }
    return {std::move(result), std::move(parent)};
}

// Pass 2: one forward sweep turns the forest (parent[i] <= i) into dense labels in order of first run.
template <typename RowSource>
LabelledRuns labelAll(std::array<int64_t, 3> dims, const RowSource& source, Connectivity connectivity,
                      const Progress& progress)
{
    auto [runs, parent] = uniteAll(dims, source, previousRowLinks(connectivity), progress);
    LabelledRuns labelled;
    for (size_t i = 0; i < parent.size(); ++i) {
        const uint32_t p = parent[i];
        if (p == i) {
            parent[i] = static_cast<uint32_t>(labelled.sizes.size());
            labelled.sizes.push_back(0);
        } else {
            parent[i] = parent[p];
        }
        labelled.sizes[parent[i]] += runs.runs[i].length();
    }
    labelled.runs = std::move(runs);
    labelled.label = std::move(parent);
    return labelled;
}

struct Box {
    std::array<int64_t, 3> lo;
    std::array<int64_t, 3> hi;  // inclusive
};

// The runs' bounding box grown by one voxel, clamped to the grid. Precondition: at least one run.
Box grownBoundingBox(const MaskRuns& solid)
{
    Box box{{solid.dims[0], solid.dims[1], solid.dims[2]}, {-1, -1, -1}};
    for (int64_t r = 0; r < solid.rowCount(); ++r) {
        const uint32_t first = solid.row_start[static_cast<size_t>(r)];
        const uint32_t last = solid.row_start[static_cast<size_t>(r + 1)];
        if (first == last) continue;
        const int64_t y = r % solid.dims[1];
        const int64_t z = r / solid.dims[1];
        box.lo = {std::min<int64_t>(box.lo[0], solid.runs[first].begin), std::min(box.lo[1], y), std::min(box.lo[2], z)};
        box.hi = {std::max<int64_t>(box.hi[0], solid.runs[last - 1].end - 1), std::max(box.hi[1], y),
                  std::max(box.hi[2], z)};
    }
    assert(box.hi[0] >= 0);
    for (int a = 0; a < 3; ++a) {
        box.lo[a] = std::max<int64_t>(0, box.lo[a] - 1);
        box.hi[a] = std::min<int64_t>(solid.dims[a] - 1, box.hi[a] + 1);
    }
    return box;
}

}  // namespace

uint64_t atLeastBits64Portable(const uint8_t* p, uint8_t threshold)
{
    uint64_t bits = 0;
    for (int i = 0; i < 64; ++i) bits |= static_cast<uint64_t>(p[i] >= threshold) << i;
    return bits;
}

uint64_t atLeastBits64(const uint8_t* p, uint8_t threshold)
{
#if defined(__SSE2__)
    const __m128i t = _mm_set1_epi8(static_cast<char>(threshold));
    uint64_t bits = 0;
    for (int k = 0; k < 4; ++k) {
        const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16 * k));
        const __m128i at_least = _mm_cmpeq_epi8(_mm_max_epu8(v, t), v);
        bits |= static_cast<uint64_t>(static_cast<uint32_t>(_mm_movemask_epi8(at_least))) << (16 * k);
    }
    return bits;
#else
    return atLeastBits64Portable(p, threshold);
#endif
}

LabelledRuns labelThreshold(const uint8_t* voxels, std::array<int64_t, 3> dims, uint8_t threshold,
                            Connectivity connectivity, const Progress& progress)
{
    const int64_t nx = dims[0];
    const int64_t ny = dims[1];
    auto source = [=](int64_t y, int64_t z, std::vector<Run>& out) {
        appendRowRuns(voxels + static_cast<size_t>((z * ny + y) * nx), nx, threshold, out);
    };
    return labelAll(dims, source, connectivity, progress);
}

LabelledRuns labelRuns(const MaskRuns& in, Connectivity connectivity, const Progress& progress)
{
    auto source = [&in](int64_t y, int64_t z, std::vector<Run>& out) {
        const auto r = static_cast<size_t>(z * in.dims[1] + y);
        out.insert(out.end(), in.runs.begin() + in.row_start[r], in.runs.begin() + in.row_start[r + 1]);
    };
    return labelAll(in.dims, source, connectivity, progress);
}

uint32_t largestLabel(const LabelledRuns& labelled)
{
    assert(!labelled.sizes.empty());
    return static_cast<uint32_t>(std::max_element(labelled.sizes.begin(), labelled.sizes.end()) - labelled.sizes.begin());
}

ComponentReport reportSelection(const LabelledRuns& labelled, uint32_t kept)
{
    ComponentReport report;
    report.component_count = static_cast<int64_t>(labelled.sizes.size());
    std::vector<int64_t> sizes(labelled.sizes.begin(), labelled.sizes.end());
    const size_t top = std::min<size_t>(10, sizes.size());
    std::partial_sort(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(top), sizes.end(), std::greater<>());
    report.largest_sizes.assign(sizes.begin(), sizes.begin() + static_cast<std::ptrdiff_t>(top));
    int64_t total = 0;
    for (const uint32_t s : labelled.sizes) total += s;
    report.kept_voxels = labelled.sizes.empty() ? 0 : labelled.sizes[kept];
    report.discarded_voxels = total - report.kept_voxels;
    return report;
}

MaskRuns selectLabel(const LabelledRuns& labelled, uint32_t kept)
{
    const MaskRuns& in = labelled.runs;
    MaskRuns out;
    out.dims = in.dims;
    // Both arrays sized exactly and made resident in one call each (makeResident()), not a page fault per 4 KiB.
    assignResident(out.row_start, in.row_start.size(), 0u);
    reserveResident(out.runs, static_cast<size_t>(std::count(labelled.label.begin(), labelled.label.end(), kept)));
    for (int64_t r = 0; r < in.rowCount(); ++r) {
        for (uint32_t i = in.row_start[static_cast<size_t>(r)]; i < in.row_start[static_cast<size_t>(r + 1)]; ++i)
            if (labelled.label[i] == kept) out.runs.push_back(in.runs[i]);
        out.row_start[static_cast<size_t>(r + 1)] = static_cast<uint32_t>(out.runs.size());
    }
    return out;
}

MaskRuns enclosedBackground(const MaskRuns& solid, const Progress& progress)
{
    // Background outside the solid's grown box reaches the border trivially, so only the box is labelled, and
    // its faces count as border: each face voxel lies on the grid border or outside the solid's box.
    const Box box = grownBoundingBox(solid);
    const std::array<int64_t, 3> box_dims{box.hi[0] - box.lo[0] + 1, box.hi[1] - box.lo[1] + 1,
                                          box.hi[2] - box.lo[2] + 1};
    const auto width = static_cast<uint32_t>(box_dims[0]);
    auto gaps = [&](int64_t y, int64_t z, std::vector<Run>& out) {
        const auto r = static_cast<size_t>((z + box.lo[2]) * solid.dims[1] + y + box.lo[1]);
        uint32_t cursor = 0;
        for (uint32_t i = solid.row_start[r]; i < solid.row_start[r + 1]; ++i) {
            const auto begin = static_cast<uint32_t>(solid.runs[i].begin - box.lo[0]);
            if (begin > cursor) out.push_back({cursor, begin});
            cursor = static_cast<uint32_t>(solid.runs[i].end - box.lo[0]);
        }
        if (cursor < width) out.push_back({cursor, width});
    };
    const LabelledRuns background = labelAll(box_dims, gaps, Connectivity::Six, progress);
    if (progress.cancelled()) return {};
    std::vector<uint8_t> open(background.sizes.size(), 0);
    const MaskRuns& bg = background.runs;
    for (int64_t r = 0; r < bg.rowCount(); ++r) {
        const int64_t y = r % box_dims[1];
        const int64_t z = r / box_dims[1];
        const bool face = y == 0 || z == 0 || y == box_dims[1] - 1 || z == box_dims[2] - 1;
        for (uint32_t i = bg.row_start[static_cast<size_t>(r)]; i < bg.row_start[static_cast<size_t>(r + 1)]; ++i)
            if (face || bg.runs[i].begin == 0 || bg.runs[i].end == width) open[background.label[i]] = 1;
    }
    MaskRuns enclosed;
    enclosed.dims = solid.dims;
    enclosed.row_start.assign(solid.row_start.size(), 0);
    for (int64_t r = 0; r < solid.rowCount(); ++r) {
        const int64_t y = r % solid.dims[1] - box.lo[1];
        const int64_t z = r / solid.dims[1] - box.lo[2];
        if (y >= 0 && y < box_dims[1] && z >= 0 && z < box_dims[2]) {
            const auto b = static_cast<size_t>(z * box_dims[1] + y);
            for (uint32_t i = bg.row_start[b]; i < bg.row_start[b + 1]; ++i)
                if (!open[background.label[i]])
                    enclosed.runs.push_back({static_cast<uint32_t>(bg.runs[i].begin + box.lo[0]),
                                             static_cast<uint32_t>(bg.runs[i].end + box.lo[0])});
        }
        enclosed.row_start[static_cast<size_t>(r + 1)] = static_cast<uint32_t>(enclosed.runs.size());
    }
    return enclosed;
}

void writeMask(const std::vector<const MaskRuns*>& sets, BinaryMask& mask, bool clear)
{
    const int64_t ny = mask.dims[1];
    const auto nx = static_cast<size_t>(mask.dims[0]);
    parallelFor(
        mask.dims[2],
        [&](int64_t z_begin, int64_t z_end) {
            uint8_t* data = mask.data.data();
            if (clear)
                std::memset(data + static_cast<size_t>(z_begin * ny) * nx, 0,
                            static_cast<size_t>((z_end - z_begin) * ny) * nx);
            for (const MaskRuns* set : sets) {
                assert(set->dims == mask.dims);
                for (auto r = static_cast<size_t>(z_begin * ny); r < static_cast<size_t>(z_end * ny); ++r)
                    for (uint32_t i = set->row_start[r]; i < set->row_start[r + 1]; ++i)
                        std::memset(data + r * nx + set->runs[i].begin, 1, set->runs[i].length());
            }
        },
        8);
}

int64_t voxelCount(const MaskRuns& runs)
{
    int64_t n = 0;
    for (const Run& run : runs.runs) n += run.length();
    return n;
}

}  // namespace fp::runs
