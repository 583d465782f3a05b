#pragma once
// ZIP containers of GE Voluson exports (.3dv, .4dv, or any file starting with the "PK" magic): the Kretz .vol
// inside, or else the DICOM files inside (as a folder of them is read), are read in memory; an archive of
// anything else is explained, not guessed at.
// The archive directory and inflate come from minizip (Debian's libminizip, zlib's contrib/minizip).
#include <filesystem>

#include "core/progress.h"
#include "core/volume.h"
#include "core/io/volume_reader.h"

namespace fp {

/// True when the file starts with a ZIP signature ("PK\3\4" local header or "PK\5\6" empty archive).
bool looksLikeZip(const std::filesystem::path& path);

/// Reads the one Kretz .vol file a ZIP archive holds, as readKretzBytes() does (errors name "ARCHIVE (ENTRY)");
/// without a .vol, its DICOM files (".dcm" names or the "DICM" preamble, in any folders of the archive) as
/// readDicomSet() reads them: a single file, or series grouped by UID with options.series choosing, each entry
/// inflated in memory, never extracted.
/// Throws InputError (file, "ZIP", reason) when the archive is unreadable or corrupt (CRC, a stream longer
/// than its entry claims), password-protected, a .vol larger than options.max_voxels bytes, DICOM files larger
/// than maxDicomFileBytes() together, holds several .vol files, or holds nothing FetalPrint reads (lists what it
/// holds); the DICOM reader's InputError naming "ARCHIVE (ENTRY)" for a DICOM file it refuses.
/// CancelledError if cancelled.
Volume readZipArchive(const std::filesystem::path& path, const ReadOptions& options = {}, const Progress& progress = {});

}  // namespace fp
