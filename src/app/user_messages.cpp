#include "app/user_messages.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QLocale>

#include "app/export_controller.h"
#include "app/export_naming.h"
#include "core/io/volume_reader.h"

namespace fp::app {

struct UserMessages {
    Q_DECLARE_TR_FUNCTIONS(UserMessages)
};

namespace {

bool knownVolumeExtension(const QString& name)
{
    const QStringList patterns = QString::fromLatin1(fp::volumeFilePatterns()).split(u' ', Qt::SkipEmptyParts);
    for (const QString& pattern : patterns)
        if (name.endsWith(pattern.mid(1), Qt::CaseInsensitive)) return true;
    return false;
}

QString readableFormats() { return UserMessages::tr("MetaImage (.mha), NRRD, NIfTI (.nii) or Voluson (.vol)"); }

}  // namespace

UserMessage openFailedMessage(const QString& path, const QString& technical, const QString& still_open)
{
    const QFileInfo info(path);
    const QString name = info.fileName().isEmpty() ? QDir::toNativeSeparators(path) : info.fileName();
    UserMessage m;
    m.title = UserMessages::tr("Could not open the scan");
    m.details = technical;
    if (!info.exists()) {
        m.text = UserMessages::tr("%1 was not found. Check that the file (or the USB stick it is on) is still there, then open it "
                    "again.").arg(name);
    } else if (info.isDir()) {
        m.text = UserMessages::tr("The folder %1 holds no scan FetalPrint can read. Open a DICOM series folder or a single scan "
                    "file.").arg(name);
    } else if (!info.isReadable()) {
        m.text = UserMessages::tr("%1 cannot be read: you have no permission to open it. Copy it to your own folder and open the "
                    "copy.").arg(name);
    } else if (info.size() == 0) {
        m.text = UserMessages::tr("%1 is empty. It was probably not copied completely: copy it from the ultrasound machine again.")
                     .arg(name);
    } else if (!knownVolumeExtension(info.fileName()) && technical.contains(QLatin1String("unknown file type"))) {
        m.text = UserMessages::tr("%1 is not a scan FetalPrint can read. Export the volume as %2 and open that file.")
                     .arg(name, readableFormats());
    } else {
        m.text = UserMessages::tr("%1 is damaged or is not the kind of file its name says. Export the volume from the ultrasound "
                    "machine again as %2.").arg(name, readableFormats());
    }
    if (!still_open.isEmpty()) m.text += QLatin1Char(' ') + UserMessages::tr("%1 stays open.").arg(still_open);
    if (!m.details.isEmpty()) m.details = UserMessages::tr("File: %1\n%2").arg(QDir::toNativeSeparators(path), technical);
    return m;
}

QString nothingToPrintReason(const QString& technical)
{
    if (technical.contains(QLatin1String("no voxel is at or above the threshold")))
        return UserMessages::tr("Nothing is as bright as the threshold: lower it.");
    if (technical.contains(QLatin1String("solid block")))
        return UserMessages::tr("The threshold is so low that the whole scan would print as one block: raise it.");
    if (technical.contains(QLatin1String("every voxel")) || technical.contains(QLatin1String("NaN")))
        return UserMessages::tr("The scan holds no picture to print (every voxel is alike). Open another scan.");
    if (technical.contains(QLatin1String("cut plane"))) {  // the flat base
        if (technical.contains(QLatin1String("keeps nothing")))
            return UserMessages::tr("The flat base cuts away the whole model: move it, or keep the other side.");
        if (technical.contains(QLatin1String("misses the model")))
            return UserMessages::tr("The flat base does not cross the model: move it until the hatched side covers part "
                                    "of it.");
        return UserMessages::tr("The flat base could not be closed cleanly there: move it a little.");
    }
    if (technical.contains(QLatin1String("crop box and scissors")))
        return UserMessages::tr("Nothing to print is left inside the crop box and cuts: widen the box or undo a cut.");
    return UserMessages::tr("Nothing would print with these settings. Try another threshold.");
}

UserMessage exportFailedMessage(const QString& technical)
{
    UserMessage m;
    m.title = UserMessages::tr("No STL was saved");
    m.details = technical;
    if (technical.contains(QLatin1String("mesh check")))
        m.text = UserMessages::tr("The print did not pass the print check, so it was not saved. Try another threshold or more "
                    "smoothing, then export again.");
    else
        m.text = UserMessages::tr("No STL was saved. %1").arg(nothingToPrintReason(technical));
    return m;
}

UserMessage exportSucceededMessage(const ExportOutcome& outcome)
{
    const QFileInfo file(outcome.path);
    UserMessage m;
    m.title = exportFormatOf(outcome.path) == ExportFormat::Threemf ? UserMessages::tr("3MF saved")
                                                                    : UserMessages::tr("STL saved");
    m.text = UserMessages::tr("%1 is saved in %2. Print size %3; it passed the print check, ready for the slicer.")
                 .arg(file.fileName(), QDir::toNativeSeparators(file.absolutePath()), outcome.printSize());
    const size_t thin = outcome.print.thin_parts.size();
    if (thin > 0)  // a warning, not a refusal: said here, where it is read, with the places in the details
        m.text += QLatin1Char(' ') +
                  (thin == 1 ? UserMessages::tr("Warning: 1 part is thinner than 0.8 mm and may break; see the details.")
                             : UserMessages::tr("Warning: %1 parts are thinner than 0.8 mm and may break; see the details.")
                                   .arg(thin));
    if (!outcome.check.printable())  // exportPrintableStl refuses these; said plainly should that ever change
        m.text = UserMessages::tr("%1 is saved in %2, but it did not pass the print check.")
                     .arg(file.fileName(), QDir::toNativeSeparators(file.absolutePath()));
    m.details = outcome.describe();
    return m;
}

QString folderProblem(const QString& folder)
{
    const QFileInfo info(folder);
    const QString shown = QDir::toNativeSeparators(folder);
    if (!info.exists()) return UserMessages::tr("The folder %1 does not exist (was a USB stick removed?).").arg(shown);
    if (!info.isDir()) return UserMessages::tr("%1 is a file, not a folder.").arg(shown);
    if (!folderIsWritable(folder)) return UserMessages::tr("You cannot save in the folder %1 (it is read-only).").arg(shown);
    return {};
}

}  // namespace fp::app
