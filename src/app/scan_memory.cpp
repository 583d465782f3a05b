#include "app/scan_memory.h"

#include <QCryptographicHash>
#include <QSettings>
#include <QStringList>

namespace fp::app {
namespace {

const QString kGroup = QStringLiteral("scans");
const QString kOrder = QStringLiteral("scans/order");

}  // namespace

QString scanContentKey(const fp::Volume& volume)
{
    QCryptographicHash hash(QCryptographicHash::Sha256);
    hash.addData(QByteArrayView(reinterpret_cast<const char*>(volume.dims.data()), sizeof volume.dims));
    hash.addData(QByteArrayView(reinterpret_cast<const char*>(volume.spacing.data()), sizeof volume.spacing));
    hash.addData(QByteArrayView(reinterpret_cast<const char*>(volume.voxels.data()),
                                static_cast<qsizetype>(volume.voxels.size())));
    return QString::fromLatin1(hash.result().toHex());
}

std::optional<ScanChoices> recallScanChoices(const QString& key)
{
    if (key.isEmpty()) return std::nullopt;
    QSettings q;
    q.beginGroup(kGroup + QLatin1Char('/') + key);
    if (!q.contains(QStringLiteral("threshold"))) return std::nullopt;
    ScanChoices c;
    bool ok = false;
    c.threshold = q.value(QStringLiteral("threshold")).toInt(&ok);
    if (!ok || c.threshold < 0 || c.threshold > 255) return std::nullopt;
    switch (q.value(QStringLiteral("connectivity"), 6).toInt()) {
    case 18: c.connectivity = fp::Connectivity::Eighteen; break;
    case 26: c.connectivity = fp::Connectivity::TwentySix; break;
    default: c.connectivity = fp::Connectivity::Six; break;
    }
    fp::SmoothingMethod method{};
    if (fp::parseSmoothingMethod(q.value(QStringLiteral("smoothing")).toString().toStdString(), method))
        c.smoothing_method = method;
    const int iterations = q.value(QStringLiteral("iterations"), -1).toInt();
    c.smoothing_iterations = iterations >= 0 && iterations <= 1000 ? iterations
                                                                   : fp::defaultSmoothing(c.smoothing_method).iterations;
    if (const auto filter = fp::parseSpeckleFilter(q.value(QStringLiteral("filter")).toString().toStdString()))
        c.speckle_filter = *filter;
    return c;
}

void rememberScanChoices(const QString& key, const ScanChoices& choices)
{
    if (key.isEmpty()) return;
    QSettings q;
    QStringList order = q.value(kOrder).toStringList();
    order.removeAll(key);
    order.prepend(key);
    while (order.size() > kMaxRememberedScans) q.remove(kGroup + QLatin1Char('/') + order.takeLast());
    q.setValue(kOrder, order);
    q.beginGroup(kGroup + QLatin1Char('/') + key);
    q.setValue(QStringLiteral("threshold"), choices.threshold);
    q.setValue(QStringLiteral("connectivity"), static_cast<int>(choices.connectivity));
    q.setValue(QStringLiteral("smoothing"), QString::fromLatin1(fp::smoothingMethodName(choices.smoothing_method)));
    q.setValue(QStringLiteral("iterations"), choices.smoothing_iterations);
    q.setValue(QStringLiteral("filter"), QString::fromStdString(fp::speckleFilterName(choices.speckle_filter)));
}

}  // namespace fp::app
