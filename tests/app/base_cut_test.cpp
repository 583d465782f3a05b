// BaseCut: the plane in the scan's mm frame for each axis, side and direction matrix, the default depth from what
// will print, the side a slice is on, the overlay's line and removed rectangle in a view, and the choice
// remembered per scan.
#include <QTest>

#include <cmath>

#include "app/base_cut.h"
#include "app/base_cut_overlay.h"
#include "app/slice_geometry.h"
#include "app_test_support.h"

namespace fp::app::test {
namespace {

fp::Volume grid(std::array<int64_t, 3> dims, std::array<double, 3> spacing)
{
    fp::Volume v;
    v.dims = dims;
    v.spacing = spacing;
    v.origin = {10.0, 20.0, 30.0};
    v.voxels.assign(static_cast<size_t>(dims[0] * dims[1] * dims[2]), 0);
    return v;
}

bool near(double a, double b) { return std::abs(a - b) < 1e-9; }

}  // namespace

class BaseCutTest : public QObject {
    Q_OBJECT
private slots:
    void planeFollowsAxisDepthAndSide()
    {
        const fp::Volume v = grid({20, 30, 40}, {0.5, 1.0, 2.0});
        BaseCut cut;
        cut.axis = 2;
        cut.depth_mm = 20.0;  // slice 10
        QVERIFY(near(baseCutSlice(cut, v.spacing), 10.0));
        QVERIFY(near(baseCutMaxDepthMm(2, v), 78.0));
        fp::CutPlane plane = cutPlaneFor(cut, v);
        QVERIFY(near(plane.point[2], 30.0 + 20.0));
        QVERIFY(near(plane.normal[0], 0.0) && near(plane.normal[1], 0.0) && plane.normal[2] > 0.0);
        QVERIFY(baseCutRemoves(cut, v.spacing, 9.0));
        QVERIFY(!baseCutRemoves(cut, v.spacing, 11.0));
        cut.keep_upper = false;
        plane = cutPlaneFor(cut, v);
        QVERIFY(plane.normal[2] < 0.0);
        QVERIFY(!baseCutRemoves(cut, v.spacing, 9.0));
        QVERIFY(baseCutRemoves(cut, v.spacing, 11.0));

        cut = {0, 5.0, true};  // x, slice 10
        plane = cutPlaneFor(cut, v);
        QVERIFY(near(plane.point[0], 15.0));
        QVERIFY(plane.normal[0] > 0.0 && near(plane.normal[1], 0.0) && near(plane.normal[2], 0.0));
    }

    void planeFollowsTheDirectionMatrix()
    {
        fp::Volume v = grid({20, 30, 40}, {1.0, 1.0, 1.0});
        v.direction = {0, 1, 0, 1, 0, 0, 0, 0, -1};  // x along y, y along x, z flipped
        const fp::CutPlane plane = cutPlaneFor({2, 5.0, true}, v);
        QVERIFY(near(plane.point[2], 30.0 - 5.0));
        QVERIFY(plane.normal[2] < 0.0);  // towards higher slice indices, which run down in z
        const fp::CutPlane x_plane = cutPlaneFor({0, 5.0, true}, v);
        QVERIFY(near(x_plane.point[1], 20.0 + 5.0));
        QVERIFY(x_plane.normal[1] > 0.0 && near(x_plane.normal[0], 0.0));
    }

    void defaultStartsATenthIntoWhatWillPrint()
    {
        const fp::Volume v = grid({20, 30, 40}, {0.5, 1.0, 2.0});
        fp::BinaryMask mask;
        mask.dims = v.dims;
        mask.data.assign(v.voxels.size(), 0);
        for (int64_t z = 10; z <= 30; ++z) mask.set(5, 5, z, 1);
        const BaseCut cut = defaultBaseCut(2, v, &mask);
        QCOMPARE(cut.axis, 2);
        QVERIFY(cut.keep_upper);
        QVERIFY(near(cut.depth_mm, 12.0 * 2.0));  // 10 + 0.1 × 20
        QVERIFY(near(defaultBaseCut(1, v, nullptr).depth_mm, 3.0));  // a tenth of 29 slices, rounded
    }

    void overlayLineAndRemovedSideInACoronalView()
    {
        // Coronal: x right, z up. A cut across z keeping the upper slices removes the bottom of the view.
        SliceGeometry g;
        g.axes = sliceAxes(SliceAxis::Coronal);
        g.dims = {20, 30, 40};
        g.spacing = {1.0, 1.0, 1.0};
        g.widget = QSizeF(400, 400);
        const BaseCut cut{2, 9.5, true};  // between slices 9 and 10
        const std::optional<QLineF> line = baseCutLine(g, cut);
        QVERIFY(line.has_value());
        QVERIFY(near(line->p1().y(), line->p2().y()));
        QVERIFY(near(line->p1().y(), g.widgetPos({0.0, 10.0}).y()));  // voxel 10's lower boundary
        const QRectF removed = baseCutRemovedRect(g, cut, 0);
        QVERIFY(near(removed.top(), line->p1().y()));
        QVERIFY(near(removed.bottom(), g.widgetPos({0.0, 0.0}).y()));
        QVERIFY(near(removed.width(), std::abs(g.widgetPos({20.0, 0.0}).x() - g.widgetPos({0.0, 0.0}).x())));
        // The axial view's slices are parallel to the plane: the whole slice or nothing.
        g.axes = sliceAxes(SliceAxis::Axial);
        QVERIFY(!baseCutLine(g, cut));
        QVERIFY(!baseCutRemovedRect(g, cut, 5).isEmpty());
        QVERIFY(baseCutRemovedRect(g, cut, 12).isEmpty());
    }

    void rememberedPerScan()
    {
        QVERIFY(!recallBaseCut(QStringLiteral("scan-a")).has_value());
        rememberBaseCut(QStringLiteral("scan-a"), BaseCut{1, 12.25, false});
        rememberBaseCut(QStringLiteral("scan-b"), std::nullopt);
        const auto a = recallBaseCut(QStringLiteral("scan-a"));
        QVERIFY(a.has_value() && a->has_value());
        QCOMPARE(**a, (BaseCut{1, 12.25, false}));
        const auto b = recallBaseCut(QStringLiteral("scan-b"));
        QVERIFY(b.has_value() && !b->has_value());
        rememberBaseCut(QStringLiteral("scan-a"), std::nullopt);  // replaced, not added
        QVERIFY(!recallBaseCut(QStringLiteral("scan-a"))->has_value());
    }
};

}  // namespace fp::app::test

using fp::app::test::BaseCutTest;
FP_APP_TEST(BaseCutTest);

#include "base_cut_test.moc"
