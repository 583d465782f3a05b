// SliceGeometry: true aspect ratio from the spacing, picking that inverts drawing, zoom about a point.
#include <QTest>

#include "app/slice_geometry.h"
#include "app_test_support.h"

namespace fp::app::test {

class SliceGeometryTest : public QObject {
    Q_OBJECT
private slots:
    void aspectRatioFollowsSpacing()
    {
        SliceGeometry g;
        g.axes = sliceAxes(SliceAxis::Coronal);  // x across, z up
        g.dims = {100, 50, 20};
        g.spacing = {0.5, 1.0, 2.0};  // 50 mm across, 40 mm up
        g.widget = QSizeF(400, 400);
        const QPointF a = g.widgetPosOf({0, 0, 0}), b = g.widgetPosOf({99, 0, 19});
        const double across = b.x() - a.x(), up = a.y() - b.y();  // z grows upwards on screen
        QVERIFY(up > 0);
        QVERIFY(std::abs(across / up - (99 * 0.5) / (19 * 2.0)) < 1e-9);
        QVERIFY(std::abs(across - 99 * 0.5 * g.pixelsPerMm()) < 1e-9);
    }

    void pickingInvertsDrawing()
    {
        for (SliceAxis axis : {SliceAxis::Axial, SliceAxis::Coronal, SliceAxis::Sagittal}) {
            SliceGeometry g;
            g.axes = sliceAxes(axis);
            g.dims = {30, 40, 50};
            g.spacing = {0.7, 1.1, 0.9};
            g.widget = QSizeF(320, 240);
            g.zoom = 1.7;
            g.pan_mm = {3.0, -2.0};
            for (const Voxel v : {Voxel{0, 0, 0}, Voxel{29, 39, 49}, Voxel{12, 20, 31}}) {
                const auto picked = g.voxelAt(g.widgetPosOf(v), v[g.axes.n]);
                QVERIFY(picked.has_value());
                QCOMPARE(*picked, v);
            }
            QVERIFY(!g.voxelAt({-500, -500}, 0).has_value());
        }
    }

    void fragmentMatrixMatchesPicking()
    {
        SliceGeometry g;
        g.axes = sliceAxes(SliceAxis::Sagittal);
        g.dims = {30, 40, 50};
        g.spacing = {0.7, 1.1, 0.9};
        g.widget = QSizeF(320, 240);
        const Voxel v{7, 13, 29};
        const QPointF p = g.widgetPosOf(v);
        const QVector4D tex = g.fragmentToTexture(1.0, v[0]) * QVector4D(float(p.x()), float(240 - p.y()), 0, 1);
        for (int a = 0; a < 3; ++a) QVERIFY(std::abs(tex[a] - (v[a] + 0.5f) / g.dims[a]) < 1e-4f);
    }

    void panKeepingHoldsThePointUnderTheMouse()
    {
        SliceGeometry g;
        g.dims = {64, 64, 64};
        g.widget = QSizeF(300, 200);
        const QPointF mouse(70, 150);
        const QPointF mm = g.planeMm(mouse);
        g.zoom = 3.0;
        g.pan_mm = g.panKeeping(mm, mouse);
        const QPointF back = g.planeMm(mouse);
        QVERIFY(std::abs(back.x() - mm.x()) < 1e-9 && std::abs(back.y() - mm.y()) < 1e-9);
    }
};

}  // namespace fp::app::test

using fp::app::test::SliceGeometryTest;
FP_APP_TEST(SliceGeometryTest);

#include "slice_geometry_test.moc"
