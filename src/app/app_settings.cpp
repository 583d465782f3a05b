#include "app/app_settings.h"

#include <QSettings>

namespace fp::app {

AppSettings AppSettings::load()
{
    AppSettings s;
    QSettings q;
    fp::SmoothingMethod method{};
    if (fp::parseSmoothingMethod(q.value("pipeline/smoothing", "laplacian").toString().toStdString(), method))
        s.smoothing_method = method;
    const int iterations = q.value("pipeline/iterations", -1).toInt();
    s.smoothing_iterations = iterations >= 0 && iterations <= 1000 ? iterations
                                                                   : fp::defaultSmoothing(s.smoothing_method).iterations;
    switch (q.value("pipeline/connectivity", 6).toInt()) {
    case 18: s.connectivity = fp::Connectivity::Eighteen; break;
    case 26: s.connectivity = fp::Connectivity::TwentySix; break;
    default: s.connectivity = fp::Connectivity::Six; break;
    }
    s.last_folder = q.value("files/last_folder").toString();
    s.export_folder = q.value("files/export_folder").toString();
    s.recent_files = q.value("files/recent").toStringList();
    s.automatic_check = q.value("print/automatic_check", true).toBool();
    while (s.recent_files.size() > kMaxRecentFiles) s.recent_files.removeLast();
    return s;
}

void AppSettings::save() const
{
    QSettings q;
    q.setValue("pipeline/smoothing", QString::fromLatin1(fp::smoothingMethodName(smoothing_method)));
    q.setValue("pipeline/iterations", smoothing_iterations);
    q.setValue("pipeline/connectivity", static_cast<int>(connectivity));
    q.setValue("files/last_folder", last_folder);
    q.setValue("files/export_folder", export_folder);
    q.setValue("files/recent", recent_files);
    q.setValue("print/automatic_check", automatic_check);
}

void AppSettings::addRecentFile(const QString& path)
{
    recent_files.removeAll(path);
    recent_files.prepend(path);
    while (recent_files.size() > kMaxRecentFiles) recent_files.removeLast();
}

}  // namespace fp::app
