// MeshView: draws the exported mesh lit and framed at once; left drag orbits, the wheel zooms.
#include <QLabel>
#include <QTest>

#include "app/mesh_view.h"
#include "app_test_support.h"

namespace fp::app::test {
namespace {

// A closed, outward-wound box of the given size in mm.
std::shared_ptr<const fp::TriangleMesh> box(float sx, float sy, float sz)
{
    auto mesh = std::make_shared<fp::TriangleMesh>();
    for (int i = 0; i < 8; ++i) mesh->vertices.push_back({(i & 1) ? sx : 0.0f, (i & 2) ? sy : 0.0f, (i & 4) ? sz : 0.0f});
    mesh->triangles = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6}, {0, 1, 4}, {1, 5, 4},
                       {2, 6, 3}, {3, 6, 7}, {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
    return mesh;
}

bool isBackground(const QColor& c) { return c.red() < 40 && c.green() < 40 && c.blue() < 40; }

}  // namespace

class MeshViewTest : public QObject {
    Q_OBJECT
private slots:
    void showsTheMeshLitAndFramed()
    {
        MeshView view;
        view.resize(300, 240);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        auto* placeholder = view.findChild<QLabel*>();
        QVERIFY(placeholder && placeholder->isVisible());
        const QImage empty = view.grabFramebuffer();
        QVERIFY(isBackground(empty.pixelColor(150, 120)));

        view.setMesh(box(80.0f, 60.0f, 120.0f));
        QVERIFY(!placeholder->isVisible());
        const QImage lit = view.grabFramebuffer();
        const QColor centre = lit.pixelColor(lit.width() / 2, lit.height() / 2);
        QVERIFY2(!isBackground(centre) && centre.red() > 60, qPrintable(centre.name()));
        QVERIFY(isBackground(lit.pixelColor(2, 2)));  // framed: the corners stay background

        QTest::mousePress(&view, Qt::LeftButton, {}, QPoint(150, 120));
        QTest::mouseMove(&view, QPoint(220, 120));
        QTest::mouseRelease(&view, Qt::LeftButton, {}, QPoint(220, 120));
        QVERIFY(view.grabFramebuffer() != lit);

        const float zoom = view.zoom();
        QWheelEvent wheel(QPointF(150, 120), view.mapToGlobal(QPointF(150, 120)), {}, QPoint(0, 240), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(&view, &wheel);
        QVERIFY(view.zoom() > zoom);
    }
};

}  // namespace fp::app::test

using fp::app::test::MeshViewTest;
FP_APP_TEST(MeshViewTest);

#include "mesh_view_test.moc"
