<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="de_DE">
  <context>
    <name>MainWindow</name>
    <message>
      <source>FetalPrint</source>
      <translation>FetalPrint</translation>
    </message>
    <message>
      <source>Axial</source>
      <translation>Axial</translation>
    </message>
    <message>
      <source>Axial slice view</source>
      <translation>Axiale Schichtansicht</translation>
    </message>
    <message>
      <source>Click to move the crosshair; wheel or Page Up/Down to change the slice; + and - to zoom</source>
      <translation>Klicken setzt das Fadenkreuz; Mausrad oder Bild auf/ab wechselt die Schicht; + und - zoomen</translation>
    </message>
    <message>
      <source>Axial slice</source>
      <translation>Axiale Schicht</translation>
    </message>
    <message>
      <source>Move through the axial slices (or use the mouse wheel, Page Up/Down, arrow keys)</source>
      <translation>Durch die axialen Schichten blättern (auch mit Mausrad, Bild auf/ab, Pfeiltasten)</translation>
    </message>
    <message>
      <source>Sagittal</source>
      <translation>Sagittal</translation>
    </message>
    <message>
      <source>Sagittal slice view</source>
      <translation>Sagittale Schichtansicht</translation>
    </message>
    <message>
      <source>Sagittal slice</source>
      <translation>Sagittale Schicht</translation>
    </message>
    <message>
      <source>Move through the sagittal slices (or use the mouse wheel, Page Up/Down, arrow keys)</source>
      <translation>Durch die sagittalen Schichten blättern (auch mit Mausrad, Bild auf/ab, Pfeiltasten)</translation>
    </message>
    <message>
      <source>Coronal</source>
      <translation>Koronal</translation>
    </message>
    <message>
      <source>Coronal slice view</source>
      <translation>Koronale Schichtansicht</translation>
    </message>
    <message>
      <source>Coronal slice</source>
      <translation>Koronale Schicht</translation>
    </message>
    <message>
      <source>Move through the coronal slices (or use the mouse wheel, Page Up/Down, arrow keys)</source>
      <translation>Durch die koronalen Schichten blättern (auch mit Mausrad, Bild auf/ab, Pfeiltasten)</translation>
    </message>
    <message>
      <source>3D preview</source>
      <translation>3D-Vorschau</translation>
    </message>
    <message>
      <source>3D preview of the print</source>
      <translation>3D-Vorschau des Drucks</translation>
    </message>
    <message>
      <source>Drag with the mouse to turn the model, wheel to zoom</source>
      <translation>Mit der Maus ziehen dreht das Modell, das Mausrad zoomt</translation>
    </message>
    <message>
      <source>Settings and export</source>
      <translation>Einstellungen und Export</translation>
    </message>
    <message>
      <source>Threshold</source>
      <translation>Schwellenwert</translation>
    </message>
    <message>
      <source>Intensity histogram</source>
      <translation>Helligkeitshistogramm</translation>
    </message>
    <message>
      <source>How many voxels have each brightness; click to set the threshold there</source>
      <translation>Wie viele Voxel jede Helligkeit haben; Klicken setzt dort den Schwellenwert</translation>
    </message>
    <message>
      <source>Voxels darker than this are fluid (drawn blue); the rest is tissue</source>
      <translation>Dunklere Voxel sind Flüssigkeit (blau), der Rest ist Gewebe</translation>
    </message>
    <message>
      <source>Voxels darker than this are fluid; the rest is tissue</source>
      <translation>Dunklere Voxel sind Flüssigkeit, der Rest ist Gewebe</translation>
    </message>
    <message>
      <source>Threshold value</source>
      <translation>Schwellenwert</translation>
    </message>
    <message>
      <source>Automatic threshold</source>
      <translation>Automatischer Schwellenwert</translation>
    </message>
    <message>
      <source>&amp;Auto</source>
      <translation>&amp;Automatisch</translation>
    </message>
    <message>
      <source>Back to the suggested threshold (Otsu), marked ▲ under the histogram</source>
      <translation>Zurück zum vorgeschlagenen Schwellenwert (Otsu), mit ▲ unter dem Histogramm markiert</translation>
    </message>
    <message>
      <source>Back to the suggested threshold</source>
      <translation>Zurück zum vorgeschlagenen Schwellenwert</translation>
    </message>
    <message>
      <source>Move the threshold until the fluid around the face is blue and the skin is not.</source>
      <translation>Den Schwellenwert verschieben, bis die Flüssigkeit um das Gesicht blau ist und die Haut nicht.</translation>
    </message>
    <message>
      <source>Surface</source>
      <translation>Oberfläche</translation>
    </message>
    <message>
      <source>&amp;Smoothing</source>
      <translation>&amp;Glättung</translation>
    </message>
    <message>
      <source>Smoothing</source>
      <translation>Glättung</translation>
    </message>
    <message>
      <source>&amp;Iterations</source>
      <translation>&amp;Durchgänge</translation>
    </message>
    <message>
      <source>Smoothing iterations</source>
      <translation>Glättungsdurchgänge</translation>
    </message>
    <message>
      <source>&amp;Connectivity</source>
      <translation>&amp;Nachbarschaft</translation>
    </message>
    <message>
      <source>Which neighbouring voxels count as touching when the largest piece is chosen</source>
      <translation>Welche Nachbarvoxel als berührend gelten, wenn das größte Stück gewählt wird</translation>
    </message>
    <message>
      <source>Connectivity</source>
      <translation>Nachbarschaft</translation>
    </message>
    <message>
      <source>C&amp;hange…</source>
      <translation>&amp;Ändern…</translation>
    </message>
    <message>
      <source>Choose the folder the STL files are saved in</source>
      <translation>Den Ordner wählen, in dem die STL-Dateien gespeichert werden</translation>
    </message>
    <message>
      <source>Change the export folder</source>
      <translation>Exportordner ändern</translation>
    </message>
    <message>
      <source>Export STL</source>
      <translation>STL exportieren</translation>
    </message>
    <message>
      <source>Builds the print and saves it as an STL file</source>
      <translation>Erstellt den Druck und speichert ihn als STL-Datei</translation>
    </message>
    <message>
      <source>Export progress</source>
      <translation>Exportfortschritt</translation>
    </message>
    <message>
      <source>Cancel</source>
      <translation>Abbrechen</translation>
    </message>
    <message>
      <source>Stops the export; no file is written</source>
      <translation>Hält den Export an; es wird keine Datei geschrieben</translation>
    </message>
    <message>
      <source>Open the folder with the STL file</source>
      <translation>Den Ordner mit der STL-Datei öffnen</translation>
    </message>
    <message>
      <source>Open &amp;Folder</source>
      <translation>Ordner ö&amp;ffnen</translation>
    </message>
    <message>
      <source>Show the folder with the STL file</source>
      <translation>Den Ordner mit der STL-Datei zeigen</translation>
    </message>
    <message>
      <source>&amp;File</source>
      <translation>&amp;Datei</translation>
    </message>
    <message>
      <source>Open &amp;Recent</source>
      <translation>&amp;Zuletzt geöffnet</translation>
    </message>
    <message>
      <source>&amp;View</source>
      <translation>&amp;Ansicht</translation>
    </message>
    <message>
      <source>&amp;Help</source>
      <translation>&amp;Hilfe</translation>
    </message>
    <message>
      <source>&amp;Open Scan…</source>
      <translation>Scan ö&amp;ffnen…</translation>
    </message>
    <message>
      <source>Ctrl+O</source>
      <translation>Ctrl+O</translation>
    </message>
    <message>
      <source>Open DICOM &amp;Folder…</source>
      <translation>DICOM-&amp;Ordner öffnen…</translation>
    </message>
    <message>
      <source>Ctrl+Shift+O</source>
      <translation>Ctrl+Shift+O</translation>
    </message>
    <message>
      <source>Export F&amp;older…</source>
      <translation>Export&amp;ordner…</translation>
    </message>
    <message>
      <source>&amp;How to Make a Print</source>
      <translation>&amp;So entsteht ein Druck</translation>
    </message>
    <message>
      <source>F1</source>
      <translation>F1</translation>
    </message>
    <message>
      <source>&amp;About FetalPrint</source>
      <translation>&amp;Über FetalPrint</translation>
    </message>
    <message>
      <source>About &amp;Qt</source>
      <translation>Über &amp;Qt</translation>
    </message>
    <message>
      <source>&amp;Export STL</source>
      <translation>STL &amp;exportieren</translation>
    </message>
    <message>
      <source>Ctrl+E</source>
      <translation>Ctrl+E</translation>
    </message>
    <message>
      <source>&amp;Quit</source>
      <translation>&amp;Beenden</translation>
    </message>
    <message>
      <source>Ctrl+Q</source>
      <translation>Ctrl+Q</translation>
    </message>
    <message>
      <source>&amp;Reset Zoom and Pan</source>
      <translation>Zoom und Verschiebung &amp;zurücksetzen</translation>
    </message>
    <message>
      <source>Ctrl+0</source>
      <translation>Ctrl+0</translation>
    </message>
  </context>
  <context>
    <name>fp::app::BaseCutPanel</name>
    <message>
      <source>Flat base</source>
      <translation>Flacher Sockel</translation>
    </message>
    <message>
      <source>Cut the model flat so it stands on its base and the face needs no supports</source>
      <translation>Das Modell flach abschneiden, damit es auf seinem Sockel steht und das Gesicht keine Stützen braucht</translation>
    </message>
    <message>
      <source>parallel to axial (z)</source>
      <translation>parallel zu axial (z)</translation>
    </message>
    <message>
      <source>parallel to coronal (y)</source>
      <translation>parallel zu koronal (y)</translation>
    </message>
    <message>
      <source>parallel to sagittal (x)</source>
      <translation>parallel zu sagittal (x)</translation>
    </message>
    <message>
      <source>Flat base: the slices the cut is parallel to</source>
      <translation>Flacher Sockel: die Schichten, zu denen der Schnitt parallel liegt</translation>
    </message>
    <message>
      <source>The cut is a straight line in the other two views</source>
      <translation>In den beiden anderen Ansichten ist der Schnitt eine gerade Linie</translation>
    </message>
    <message>
      <source>Flat base: depth, by slice</source>
      <translation>Flacher Sockel: Tiefe, nach Schicht</translation>
    </message>
    <message>
      <source> mm</source>
      <translation> mm</translation>
    </message>
    <message>
      <source>Flat base: depth in mm from the first slice</source>
      <translation>Flacher Sockel: Tiefe in mm ab der ersten Schicht</translation>
    </message>
    <message>
      <source>Where the cut lies, in mm from the scan's first slice</source>
      <translation>Wo der Schnitt liegt, in mm ab der ersten Schicht des Scans</translation>
    </message>
    <message>
      <source>At crosshair</source>
      <translation>Am Fadenkreuz</translation>
    </message>
    <message>
      <source>Put the cut through the crosshair</source>
      <translation>Den Schnitt durch das Fadenkreuz legen</translation>
    </message>
    <message>
      <source>Keep other side</source>
      <translation>Andere Seite behalten</translation>
    </message>
    <message>
      <source>Remove the other side of the cut instead</source>
      <translation>Stattdessen die andere Seite des Schnitts entfernen</translation>
    </message>
    <message>
      <source>The hatched side is removed; the cut is closed with a flat face the model stands on.</source>
      <translation>Die schraffierte Seite wird entfernt; der Schnitt wird mit einer flachen Fläche geschlossen, auf der das Modell steht.</translation>
    </message>
    <message>
      <source>Now keeps the slices after the cut; click to keep those before it</source>
      <translation>Behält jetzt die Schichten nach dem Schnitt; klicken, um die davor zu behalten</translation>
    </message>
    <message>
      <source>Now keeps the slices before the cut; click to keep those after it</source>
      <translation>Behält jetzt die Schichten vor dem Schnitt; klicken, um die danach zu behalten</translation>
    </message>
  </context>
  <context>
    <name>fp::app::ExportFormatCombo</name>
    <message>
      <source>STL: every slicer. 3MF: smaller, opens in PrusaSlicer, Cura and Bambu Studio with its size</source>
      <translation>STL: jeder Slicer. 3MF: kleiner, öffnet sich in PrusaSlicer, Cura und Bambu Studio in seiner Größe</translation>
    </message>
    <message>
      <source>File format</source>
      <translation>Dateiformat</translation>
    </message>
  </context>
  <context>
    <name>HelpDialogs</name>
    <message>
      <source>Qt (Core, GUI, Widgets, OpenGL, Concurrent)</source>
      <translation>Qt (Core, GUI, Widgets, OpenGL, Concurrent)</translation>
    </message>
    <message>
      <source>LGPL 3.0</source>
      <translation>LGPL 3.0</translation>
    </message>
    <message>
      <source>zlib</source>
      <translation>zlib</translation>
    </message>
    <message>
      <source>zlib license</source>
      <translation>zlib-Lizenz</translation>
    </message>
    <message>
      <source>OpenGL driver (Mesa or the graphics card's)</source>
      <translation>OpenGL-Treiber (Mesa oder der der Grafikkarte)</translation>
    </message>
    <message>
      <source>at run time</source>
      <translation>zur Laufzeit</translation>
    </message>
    <message>
      <source>MIT (Mesa)</source>
      <translation>MIT (Mesa)</translation>
    </message>
    <message>
      <source>GNU C++ library</source>
      <translation>GNU-C++-Bibliothek</translation>
    </message>
    <message>
      <source>GPL 3.0 with the runtime exception</source>
      <translation>GPL 3.0 mit Laufzeit-Ausnahme</translation>
    </message>
    <message>
      <source>&lt;h3&gt;FetalPrint %1&lt;/h3&gt;&lt;p&gt;Turns a fetal 3D ultrasound scan into a model for a 3D printer.&lt;/p&gt;&lt;p&gt;Libraries:&lt;/p&gt;&lt;table cellspacing='6'&gt;%2&lt;/table&gt;</source>
      <translation>&lt;h3&gt;FetalPrint %1&lt;/h3&gt;&lt;p&gt;Macht aus einem fetalen 3D-Ultraschall ein Modell für den 3D-Drucker.&lt;/p&gt;&lt;p&gt;Bibliotheken:&lt;/p&gt;&lt;table cellspacing='6'&gt;%2&lt;/table&gt;</translation>
    </message>
    <message>
      <source>How to make a print</source>
      <translation>So entsteht ein Druck</translation>
    </message>
    <message>
      <source>About FetalPrint</source>
      <translation>Über FetalPrint</translation>
    </message>
  </context>
  <context>
    <name>fp::app::HistogramWidget</name>
    <message>
      <source>Intensity histogram (log scale). Click or drag to set the threshold.</source>
      <translation>Helligkeitshistogramm (logarithmisch). Klicken oder ziehen, um den Schwellenwert zu setzen.</translation>
    </message>
    <message>
      <source>no scan</source>
      <translation>kein Scan</translation>
    </message>
  </context>
  <context>
    <name>fp::app::MainWindow</name>
    <message>
      <source>3D preview</source>
      <translation>3D-Vorschau</translation>
    </message>
    <message>
      <source>below the threshold (fluid)</source>
      <translation>unter dem Schwellenwert (Flüssigkeit)</translation>
    </message>
    <message>
      <source>will print (largest piece)</source>
      <translation>wird gedruckt (größtes Stück)</translation>
    </message>
    <message>
      <source>above the threshold, left out</source>
      <translation>über dem Schwellenwert, weggelassen</translation>
    </message>
    <message>
      <source>Laplacian</source>
      <translation>Laplace</translation>
    </message>
    <message>
      <source>Taubin</source>
      <translation>Taubin</translation>
    </message>
    <message>
      <source>None</source>
      <translation>Keine</translation>
    </message>
    <message>
      <source>6 (faces)</source>
      <translation>6 (Flächen)</translation>
    </message>
    <message>
      <source>18 (faces, edges)</source>
      <translation>18 (Flächen, Kanten)</translation>
    </message>
    <message>
      <source>26 (faces, edges, corners)</source>
      <translation>26 (Flächen, Kanten, Ecken)</translation>
    </message>
    <message>
      <source>Press Export to see the print here</source>
      <translation>Auf „STL exportieren“ drücken, um den Druck hier zu sehen</translation>
    </message>
    <message>
      <source>Export cancelled; no file was written.</source>
      <translation>Export abgebrochen; es wurde keine Datei geschrieben.</translation>
    </message>
    <message>
      <source>Voxel read-out</source>
      <translation>Voxel-Anzeige</translation>
    </message>
    <message>
      <source>Last message</source>
      <translation>Letzte Meldung</translation>
    </message>
    <message>
      <source>Reading %p%</source>
      <translation>Lesen %p %</translation>
    </message>
    <message>
      <source>Could not open %1</source>
      <translation>%1 konnte nicht geöffnet werden</translation>
    </message>
    <message>
      <source>&amp;Edit</source>
      <translation>&amp;Bearbeiten</translation>
    </message>
    <message>
      <source>&amp;Undo</source>
      <translation>&amp;Rückgängig</translation>
    </message>
    <message>
      <source>&amp;Redo</source>
      <translation>&amp;Wiederholen</translation>
    </message>
    <message>
      <source>Checked, not saved yet</source>
      <translation>Geprüft, noch nicht gespeichert</translation>
    </message>
    <message>
      <source>Export &amp;3MF</source>
      <translation>Als &amp;3MF exportieren</translation>
    </message>
    <message>
      <source>The scan could not be filtered or read again: %1</source>
      <translation>Der Scan konnte nicht gefiltert oder neu gelesen werden: %1</translation>
    </message>
    <message>
      <source>Volumes (%1);;All files (*)</source>
      <translation>Volumen (%1);;Alle Dateien (*)</translation>
    </message>
    <message>
      <source>Open scan</source>
      <translation>Scan öffnen</translation>
    </message>
    <message>
      <source>Open a DICOM series folder</source>
      <translation>Einen DICOM-Serienordner öffnen</translation>
    </message>
    <message>
      <source>Choose the folder for STL files</source>
      <translation>Den Ordner für STL-Dateien wählen</translation>
    </message>
    <message>
      <source>Saves to %1</source>
      <translation>Speichert in %1</translation>
    </message>
    <message>
      <source>Export folder: %1</source>
      <translation>Exportordner: %1</translation>
    </message>
    <message>
      <source>Opening %1…</source>
      <translation>%1 wird geöffnet…</translation>
    </message>
    <message>
      <source>Opened %1</source>
      <translation>%1 geöffnet</translation>
    </message>
    <message>
      <source>Out of date — export again: the settings changed since this print was made.</source>
      <translation>Veraltet – erneut exportieren: Die Einstellungen haben sich seit diesem Druck geändert.</translation>
    </message>
    <message>
      <source>3D preview (out of date)</source>
      <translation>3D-Vorschau (veraltet)</translation>
    </message>
    <message>
      <source>Open a scan: File → Open, drop a file on this window, or name it on the command line.</source>
      <translation>Einen Scan öffnen: Datei → Scan öffnen, eine Datei auf dieses Fenster ziehen oder sie auf der Kommandozeile nennen.</translation>
    </message>
    <message>
      <source>FetalPrint</source>
      <translation>FetalPrint</translation>
    </message>
    <message>
      <source>%1 — FetalPrint</source>
      <translation>%1 – FetalPrint</translation>
    </message>
    <message>
      <source>%1 · %2 = %3 (0–%4)</source>
      <translation>%1 · %2 = %3 (0–%4)</translation>
    </message>
    <message>
      <source>%1 (%2, %3, %4)  %5, %6, %7 mm  intensity %8</source>
      <translation>%1 (%2, %3, %4)  %5, %6, %7 mm  Helligkeit %8</translation>
    </message>
    <message>
      <source>Crosshair</source>
      <translation>Fadenkreuz</translation>
    </message>
    <message>
      <source>Mouse</source>
      <translation>Maus</translation>
    </message>
    <message>
      <source> (file value %1)</source>
      <translation> (Dateiwert %1)</translation>
    </message>
    <message>
      <source> &lt; threshold</source>
      <translation> &lt; Schwellenwert</translation>
    </message>
    <message>
      <source> ≥ threshold</source>
      <translation> ≥ Schwellenwert</translation>
    </message>
    <message>
      <source>Clear List</source>
      <translation>Liste leeren</translation>
    </message>
    <message>
      <source>Build the print and save it as a 3MF file (Ctrl+E)</source>
      <translation>Den Druck erstellen und als 3MF-Datei speichern (Strg+E)</translation>
    </message>
    <message>
      <source>Build the print and save it as an STL file (Ctrl+E)</source>
      <translation>Den Druck erstellen und als STL-Datei speichern (Strg+E)</translation>
    </message>
    <message>
      <source>Exporting…</source>
      <translation>Exportiere…</translation>
    </message>
    <message>
      <source>Export 3MF</source>
      <translation>3MF exportieren</translation>
    </message>
    <message>
      <source>Export STL</source>
      <translation>STL exportieren</translation>
    </message>
    <message>
      <source>An export is running.</source>
      <translation>Ein Export läuft.</translation>
    </message>
    <message>
      <source>Wait until the scan is open.</source>
      <translation>Warten, bis der Scan geöffnet ist.</translation>
    </message>
    <message>
      <source>Wait until the scan is updated.</source>
      <translation>Warten Sie, bis der Scan aktualisiert ist.</translation>
    </message>
    <message>
      <source>Open a scan first (File → Open).</source>
      <translation>Zuerst einen Scan öffnen (Datei → Scan öffnen).</translation>
    </message>
    <message>
      <source>Nothing would print: %1</source>
      <translation>Es würde nichts gedruckt: %1</translation>
    </message>
    <message>
      <source>Export progress</source>
      <translation>Exportfortschritt</translation>
    </message>
    <message>
      <source>Export not started: no folder chosen.</source>
      <translation>Export nicht gestartet: kein Ordner gewählt.</translation>
    </message>
    <message>
      <source>Building the print…</source>
      <translation>Der Druck wird erstellt…</translation>
    </message>
    <message>
      <source>The STL could not be saved as %1.</source>
      <translation>Die STL-Datei konnte nicht als %1 gespeichert werden.</translation>
    </message>
    <message>
      <source>Export not saved: %1</source>
      <translation>Export nicht gespeichert: %1</translation>
    </message>
    <message>
      <source>Surface made by %1</source>
      <translation>Oberfläche erstellt mit %1</translation>
    </message>
    <message>
      <source>Saved %1
Print size %2
Passed the print check.</source>
      <translation>%1 gespeichert
Druckgröße %2
Druckprüfung bestanden.</translation>
    </message>
    <message>
      <source>Saved %1 (%2); it passed the print check.</source>
      <translation>%1 gespeichert (%2); Druckprüfung bestanden.</translation>
    </message>
    <message>
      <source>Quit during the export?</source>
      <translation>Während des Exports beenden?</translation>
    </message>
    <message>
      <source>An export is running. If you quit now, no STL is saved.</source>
      <translation>Ein Export läuft. Wenn Sie jetzt beenden, wird keine STL-Datei gespeichert.</translation>
    </message>
    <message>
      <source>&amp;Quit Anyway</source>
      <translation>Trotzdem &amp;beenden</translation>
    </message>
  </context>
  <context>
    <name>fp::app::MeshView</name>
    <message>
      <source>Press Export to see the print here</source>
      <translation>Auf „STL exportieren“ drücken, um den Druck hier zu sehen</translation>
    </message>
  </context>
  <context>
    <name>fp::app::PrintCheckPanel</name>
    <message>
      <source>Before you print</source>
      <translation>Vor dem Drucken</translation>
    </message>
    <message>
      <source>Check print</source>
      <translation>Druck prüfen</translation>
    </message>
    <message>
      <source>Build the print without saving it: size, filament, file size and thin parts</source>
      <translation>Den Druck erstellen, ohne ihn zu speichern: Größe, Filament, Dateigröße und dünne Stellen</translation>
    </message>
    <message>
      <source>Cancel</source>
      <translation>Abbrechen</translation>
    </message>
    <message>
      <source>Cancel the print check</source>
      <translation>Die Druckprüfung abbrechen</translation>
    </message>
    <message>
      <source>Automatically</source>
      <translation>Automatisch</translation>
    </message>
    <message>
      <source>Check the print by itself whenever the settings rest, so that Export only has to save it</source>
      <translation>Den Druck selbsttätig prüfen, sobald die Einstellungen ruhen, damit Exportieren ihn nur noch speichern muss</translation>
    </message>
    <message>
      <source>The check failed: %1</source>
      <translation>Die Prüfung ist fehlgeschlagen: %1</translation>
    </message>
    <message>
      <source>Starting…</source>
      <translation>Startet…</translation>
    </message>
    <message>
      <source>Building the print to check it; nothing is saved.</source>
      <translation>Der Druck wird zur Prüfung erstellt; nichts wird gespeichert.</translation>
    </message>
    <message>
      <source>Checking…</source>
      <translation>Prüft…</translation>
    </message>
    <message>
      <source>The print is checked by itself when the settings rest: the size, the filament, the file size and any parts too thin to print, before you save.</source>
      <translation>Der Druck wird selbsttätig geprüft, sobald die Einstellungen ruhen: Größe, Filament, Dateigröße und zu dünne Teile, noch vor dem Speichern.</translation>
    </message>
    <message>
      <source>Check print shows the size, the filament, the file size and any parts too thin to print, before you save.</source>
      <translation>„Druck prüfen“ zeigt vor dem Speichern Größe, Filament, Dateigröße und Stellen, die zu dünn zum Drucken sind.</translation>
    </message>
    <message>
      <source>Settings changed since this summary; check again.</source>
      <translation>Die Einstellungen haben sich seit dieser Übersicht geändert; bitte erneut prüfen.</translation>
    </message>
    <message>
      <source>The file saved:</source>
      <translation>Die gespeicherte Datei:</translation>
    </message>
    <message>
      <source>If you export now:</source>
      <translation>Wenn Sie jetzt exportieren:</translation>
    </message>
  </context>
  <context>
    <name>fp::app::PrintMaskPreview</name>
    <message>
      <source>Finding what will print…</source>
      <translation>Es wird ermittelt, was gedruckt wird…</translation>
    </message>
  </context>
  <context>
    <name>fp::app::PrintPrepPanel</name>
    <message>
      <source>Print preparation</source>
      <translation>Druckvorbereitung</translation>
    </message>
    <message>
      <source>The voxels kept, by index, inclusive; or drag the box's edges in a slice view</source>
      <translation>Die behaltenen Voxel nach Index, einschließlich; oder die Kanten des Rahmens in einer Schnittansicht ziehen</translation>
    </message>
    <message>
      <source>Whole scan</source>
      <translation>Ganzer Scan</translation>
    </message>
    <message>
      <source>Back to the whole scan (no crop)</source>
      <translation>Zurück zum ganzen Scan (kein Zuschnitt)</translation>
    </message>
    <message>
      <source>from</source>
      <translation>von</translation>
    </message>
    <message>
      <source>to</source>
      <translation>bis</translation>
    </message>
    <message>
      <source>First %1 index kept</source>
      <translation>Erster behaltener %1-Index</translation>
    </message>
    <message>
      <source>Last %1 index kept</source>
      <translation>Letzter behaltener %1-Index</translation>
    </message>
    <message>
      <source>Crop box: first %1 slice kept</source>
      <translation>Zuschnitt: erste behaltene %1-Schicht</translation>
    </message>
    <message>
      <source>Crop box: last %1 slice kept</source>
      <translation>Zuschnitt: letzte behaltene %1-Schicht</translation>
    </message>
    <message>
      <source>✂ Scissors</source>
      <translation>✂ Schere</translation>
    </message>
    <message>
      <source>Draw a closed outline in a slice view to cut through the whole scan along that view</source>
      <translation>Eine geschlossene Umrisslinie in einer Schnittansicht zeichnen, um den ganzen Scan entlang dieser Ansicht zu schneiden</translation>
    </message>
    <message>
      <source>cut inside</source>
      <translation>innen wegschneiden</translation>
    </message>
    <message>
      <source>keep inside</source>
      <translation>innen behalten</translation>
    </message>
    <message>
      <source>Click points in a slice view; double-click or Enter closes the outline, Backspace removes a point, Esc cancels. Undo: Ctrl+Z.</source>
      <translation>Punkte in einer Schnittansicht klicken; Doppelklick oder Eingabe schließt die Umrisslinie, Rücktaste entfernt einen Punkt, Esc bricht ab. Rückgängig: Strg+Z.</translation>
    </message>
    <message>
      <source>Clear cuts</source>
      <translation>Schnitte löschen</translation>
    </message>
    <message>
      <source>Scan size</source>
      <translation>Scangröße</translation>
    </message>
    <message>
      <source>Longest side</source>
      <translation>Längste Seite</translation>
    </message>
    <message>
      <source>Scale</source>
      <translation>Maßstab</translation>
    </message>
    <message>
      <source>Print size: how it is chosen</source>
      <translation>Druckgröße: wie sie gewählt wird</translation>
    </message>
    <message>
      <source>Print size: longest side in mm, or scale in percent</source>
      <translation>Druckgröße: längste Seite in mm oder Maßstab in Prozent</translation>
    </message>
    <message>
      <source>&lt;b&gt;Print size&lt;/b&gt;</source>
      <translation>&lt;b&gt;Druckgröße&lt;/b&gt;</translation>
    </message>
    <message>
      <source> mm</source>
      <translation> mm</translation>
    </message>
    <message>
      <source> %</source>
      <translation> %</translation>
    </message>
    <message>
      <source>Printed size: waiting for what will print…</source>
      <translation>Druckgröße: warte darauf, was gedruckt wird…</translation>
    </message>
    <message>
      <source>Prints at about %1 × %2 × %3 mm (%4 %)</source>
      <translation>Wird etwa %1 × %2 × %3 mm groß gedruckt (%4 %)</translation>
    </message>
    <message>
      <source>&lt;b&gt;Crop box&lt;/b&gt; %1 × %2 × %3 mm</source>
      <translation>&lt;b&gt;Zuschnitt&lt;/b&gt; %1 × %2 × %3 mm</translation>
    </message>
    <message>
      <source>&lt;b&gt;Crop box&lt;/b&gt; whole scan</source>
      <translation>&lt;b&gt;Zuschnitt&lt;/b&gt; ganzer Scan</translation>
    </message>
    <message>
      <source>No scissors cuts</source>
      <translation>Keine Scherenschnitte</translation>
    </message>
    <message>
      <source>1 scissors cut</source>
      <translation>1 Scherenschnitt</translation>
    </message>
    <message>
      <source>%1 scissors cuts</source>
      <translation>%1 Scherenschnitte</translation>
    </message>
  </context>
  <context>
    <name>QObject</name>
    <message>
      <source>GPU compute shaders</source>
      <translation>GPU-Compute-Shader</translation>
    </message>
    <message>
      <source>CPU reference</source>
      <translation>CPU-Referenz</translation>
    </message>
    <message>
      <source> — the GPU extractor failed: %1</source>
      <translation> – die GPU-Extraktion ist fehlgeschlagen: %1</translation>
    </message>
    <message>
      <source>Saved %1

%2 triangles; print size %3
Mesh check: %4
Surface extracted by: %5
Stage times:
%6</source>
      <translation>%1 gespeichert

%2 Dreiecke; Druckgröße %3
Netzprüfung: %4
Oberfläche erstellt mit: %5
Zeiten der Schritte:
%6</translation>
    </message>
    <message>
      <source>
Print summary:
%1</source>
      <translation>
Druckübersicht:
%1</translation>
    </message>
    <message>
      <source>Saved %1
%2 triangles, %3
%4</source>
      <translation>%1 gespeichert
%2 Dreiecke, %3
%4</translation>
    </message>
    <message>
      <source>Closed and printable (1 shell).</source>
      <translation>Geschlossen und druckbar (1 Hülle).</translation>
    </message>
    <message>
      <source>Saved %1 — %2 triangles — %3</source>
      <translation>%1 gespeichert – %2 Dreiecke – %3</translation>
    </message>
    <message>
      <source>%1 × %2 × %3 mm</source>
      <translation>%1 × %2 × %3 mm</translation>
    </message>
    <message>
      <source>FetalPrint needs OpenGL %1.%2 (core profile) to show the scan.</source>
      <translation>FetalPrint braucht OpenGL %1.%2 (Core-Profil), um den Scan zu zeigen.</translation>
    </message>
    <message>
      <source>

This computer could not create an OpenGL context at all. Update the graphics driver, or run the command-line tool fetalprint-cli instead.</source>
      <translation>

Dieser Computer konnte überhaupt keinen OpenGL-Kontext erzeugen. Bitte den Grafiktreiber aktualisieren oder stattdessen das Kommandozeilenprogramm fetalprint-cli verwenden.</translation>
    </message>
    <message>
      <source>unknown</source>
      <translation>unbekannt</translation>
    </message>
    <message>
      <source>

This computer offers OpenGL %1.%2%3 (%4). Update the graphics driver, or run the command-line tool fetalprint-cli instead.</source>
      <translation>

Dieser Computer bietet OpenGL %1.%2%3 (%4). Bitte den Grafiktreiber aktualisieren oder stattdessen das Kommandozeilenprogramm fetalprint-cli verwenden.</translation>
    </message>
    <message>
      <source> core</source>
      <translation> Core</translation>
    </message>
    <message>
      <source>Will print one piece of %1 cm³.</source>
      <translation>Gedruckt wird ein Stück von %1 cm³.</translation>
    </message>
    <message>
      <source>%1 other %2 above the threshold left out (%3 cm³).</source>
      <translation>%1 weitere %2 über dem Schwellenwert weggelassen (%3 cm³).</translation>
    </message>
    <message>
      <source>piece</source>
      <translation>Stück</translation>
    </message>
    <message>
      <source>pieces</source>
      <translation>Stücke</translation>
    </message>
    <message>
      <source>The crop box and scissors cut away %1 cm³.</source>
      <translation>Zuschnitt und Schere entfernen %1 cm³.</translation>
    </message>
    <message>
      <source>%1 mm thick over %2 × %3 × %4 mm, in the scan at %5, %6, %7 mm</source>
      <translation>%1 mm dick auf %2 × %3 × %4 mm, im Scan bei %5, %6, %7 mm</translation>
    </message>
    <message>
      <source>Warning: 1 part is thinner than %1 mm and may break or not print:</source>
      <translation>Warnung: 1 Stelle ist dünner als %1 mm und kann brechen oder fehlen:</translation>
    </message>
    <message>
      <source>Warning: %1 parts are thinner than %2 mm and may break or not print:</source>
      <translation>Warnung: %1 Stellen sind dünner als %2 mm und können brechen oder fehlen:</translation>
    </message>
    <message>
      <source>Size %1 × %2 × %3 mm, volume %4 cm³</source>
      <translation>Größe %1 × %2 × %3 mm, Volumen %4 cm³</translation>
    </message>
    <message>
      <source>PLA about %1 g at %2 % infill (%3 g solid)</source>
      <translation>PLA etwa %1 g bei %2 % Füllung (%3 g massiv)</translation>
    </message>
    <message>
      <source>%1 triangles, STL file %2 MB</source>
      <translation>%1 Dreiecke, STL-Datei %2 MB</translation>
    </message>
    <message>
      <source>Stands on a flat base of %1 cm²</source>
      <translation>Steht auf einem flachen Sockel von %1 cm²</translation>
    </message>
    <message>
      <source>The cut left 1 loose piece; only the largest piece prints.</source>
      <translation>Der Schnitt hat 1 loses Teil abgetrennt; nur das größte Teil wird gedruckt.</translation>
    </message>
    <message>
      <source>The cut left %1 loose pieces; only the largest piece prints.</source>
      <translation>Der Schnitt hat %1 lose Teile abgetrennt; nur das größte Teil wird gedruckt.</translation>
    </message>
    <message>
      <source>Needs support under %1 cm² that faces down</source>
      <translation>Braucht Stützen unter %1 cm², die nach unten zeigen</translation>
    </message>
    <message>
      <source>Needs no support</source>
      <translation>Braucht keine Stützen</translation>
    </message>
    <message>
      <source>Thin parts were not looked for.</source>
      <translation>Nach dünnen Stellen wurde nicht gesucht.</translation>
    </message>
    <message>
      <source>No part is thinner than %1 mm.</source>
      <translation>Keine Stelle ist dünner als %1 mm.</translation>
    </message>
    <message>
      <source>… and %1 more</source>
      <translation>… und %1 weitere</translation>
    </message>
    <message>
      <source>Show</source>
      <translation>Zeigen</translation>
    </message>
    <message>
      <source>the CPU extractor was chosen ($FETALPRINT_EXTRACTOR=cpu)</source>
      <translation>die CPU-Extraktion wurde gewählt ($FETALPRINT_EXTRACTOR=cpu)</translation>
    </message>
    <message>
      <source>this platform cannot use OpenGL on a worker thread</source>
      <translation>diese Plattform kann OpenGL nicht in einem Hintergrund-Thread nutzen</translation>
    </message>
    <message>
      <source>no offscreen OpenGL surface</source>
      <translation>keine OpenGL-Offscreen-Fläche</translation>
    </message>
    <message>
      <source>this build has no GPU extractor</source>
      <translation>diese Version hat keine GPU-Extraktion</translation>
    </message>
    <message>
      <source>Choose where to save</source>
      <translation>Speicherort wählen</translation>
    </message>
    <message>
      <source>Save the STL somewhere else?</source>
      <translation>Die STL-Datei woanders speichern?</translation>
    </message>
    <message>
      <source>Save STL as</source>
      <translation>STL speichern unter</translation>
    </message>
    <message>
      <source>STL files (*.stl)</source>
      <translation>STL-Dateien (*.stl)</translation>
    </message>
    <message>
      <source>This volume (%1 × %2 × %3 voxels) is larger than this graphics card can show (%4 per side). It can still be exported.</source>
      <translation>Dieses Volumen (%1 × %2 × %3 Voxel) ist größer, als diese Grafikkarte zeigen kann (%4 je Seite). Exportieren lässt es sich trotzdem.</translation>
    </message>
    <message>
      <source>The graphics card has too little memory to show this volume. It can still be exported.</source>
      <translation>Die Grafikkarte hat zu wenig Speicher, um dieses Volumen zu zeigen. Exportieren lässt es sich trotzdem.</translation>
    </message>
  </context>
  <context>
    <name>fp::app::RegionEditor</name>
    <message>
      <source>Crop box</source>
      <translation>Zuschnitt</translation>
    </message>
    <message>
      <source>Reset crop box</source>
      <translation>Zuschnitt zurücksetzen</translation>
    </message>
    <message>
      <source>Drag crop box</source>
      <translation>Zuschnitt ziehen</translation>
    </message>
    <message>
      <source>Scissors cut</source>
      <translation>Scherenschnitt</translation>
    </message>
    <message>
      <source>Scissors keep</source>
      <translation>Schere behält</translation>
    </message>
    <message>
      <source>Clear scissors cuts</source>
      <translation>Scherenschnitte löschen</translation>
    </message>
    <message>
      <source>No flat base</source>
      <translation>Kein flacher Sockel</translation>
    </message>
    <message>
      <source>Move flat base</source>
      <translation>Flachen Sockel verschieben</translation>
    </message>
    <message>
      <source>Flat base</source>
      <translation>Flacher Sockel</translation>
    </message>
  </context>
  <context>
    <name>fp::app::ScanPanel</name>
    <message>
      <source>Scan</source>
      <translation>Scan</translation>
    </message>
    <message>
      <source>Filtering %p%</source>
      <translation>Filtern %p%</translation>
    </message>
    <message>
      <source>Reading %p%</source>
      <translation>Lesen %p%</translation>
    </message>
    <message>
      <source>Series shown of the DICOM folder</source>
      <translation>Angezeigte Serie des DICOM-Ordners</translation>
    </message>
    <message>
      <source>Se&amp;ries</source>
      <translation>Se&amp;rie</translation>
    </message>
    <message>
      <source>Volume shown of the DICOM file</source>
      <translation>Angezeigtes Volumen der DICOM-Datei</translation>
    </message>
    <message>
      <source>Vo&amp;lume</source>
      <translation>Vo&amp;lumen</translation>
    </message>
    <message>
      <source>This file holds a 4D scan: several volumes, one after another in time. Choose the one where the face is clearest.</source>
      <translation>Diese Datei enthält einen 4D-Scan: mehrere Volumen, zeitlich nacheinander. Wählen Sie das, in dem das Gesicht am klarsten ist.</translation>
    </message>
    <message>
      <source>Volume shown of the 4D scan</source>
      <translation>Angezeigtes Volumen des 4D-Scans</translation>
    </message>
    <message>
      <source>off</source>
      <translation>aus</translation>
    </message>
    <message>
      <source> volumes</source>
      <translation> Volumen</translation>
    </message>
    <message>
      <source>Averages this many consecutive volumes: less speckle, but blurred where the baby moved between them</source>
      <translation>Mittelt so viele aufeinanderfolgende Volumen: weniger Speckle, aber unscharf, wo sich das Baby dazwischen bewegt hat</translation>
    </message>
    <message>
      <source>Volumes averaged</source>
      <translation>Gemittelte Volumen</translation>
    </message>
    <message>
      <source>Vol&amp;ume</source>
      <translation>V&amp;olumen</translation>
    </message>
    <message>
      <source>Avera&amp;ge</source>
      <translation>&amp;Mitteln</translation>
    </message>
    <message>
      <source>Off</source>
      <translation>Aus</translation>
    </message>
    <message>
      <source>Median 3×3×3</source>
      <translation>Median 3×3×3</translation>
    </message>
    <message>
      <source>Median 5×5×5</source>
      <translation>Median 5×5×5</translation>
    </message>
    <message>
      <source>Gaussian</source>
      <translation>Gauß</translation>
    </message>
    <message>
      <source>Smooths the speckle of the ultrasound before the threshold. Median keeps edges sharp (5×5×5 is stronger); Gaussian blurs by σ millimetres.</source>
      <translation>Glättet das Speckle des Ultraschalls vor dem Schwellenwert. Median erhält scharfe Kanten (5×5×5 wirkt stärker); Gauß zeichnet um σ Millimeter weich.</translation>
    </message>
    <message>
      <source>Speckle filter</source>
      <translation>Speckle-Filter</translation>
    </message>
    <message>
      <source> mm</source>
      <translation> mm</translation>
    </message>
    <message>
      <source>How far the Gaussian blurs, in millimetres</source>
      <translation>Wie weit der Gauß-Filter weichzeichnet, in Millimetern</translation>
    </message>
    <message>
      <source>Gaussian filter width σ in millimetres</source>
      <translation>Breite σ des Gauß-Filters in Millimetern</translation>
    </message>
    <message>
      <source>Speckle fil&amp;ter</source>
      <translation>Speckle-Fil&amp;ter</translation>
    </message>
    <message>
      <source>Progress of reading or filtering the scan</source>
      <translation>Fortschritt beim Lesen oder Filtern des Scans</translation>
    </message>
    <message>
      <source>Cancel</source>
      <translation>Abbrechen</translation>
    </message>
    <message>
      <source>Stop; the scan stays as it is shown</source>
      <translation>Anhalten; der Scan bleibt, wie er angezeigt wird</translation>
    </message>
    <message>
      <source>to %1 of %2</source>
      <translation>bis %1 von %2</translation>
    </message>
    <message>
      <source>of %1</source>
      <translation>von %1</translation>
    </message>
    <message>
      <source>This folder holds several series (scans); choose the one to print.</source>
      <translation>Dieser Ordner enthält mehrere Serien (Scans); wählen Sie die zu druckende.</translation>
    </message>
    <message>
      <source>This file holds several volumes (stacks, time points or repeats); choose the one to print.</source>
      <translation>Diese Datei enthält mehrere Volumen (Stapel, Zeitpunkte oder Wiederholungen); wählen Sie das zu druckende.</translation>
    </message>
    <message>
      <source>off (the scan as read)</source>
      <translation>aus (der Scan, wie gelesen)</translation>
    </message>
    <message>
      <source>median 3×3×3</source>
      <translation>Median 3×3×3</translation>
    </message>
    <message>
      <source>median 5×5×5</source>
      <translation>Median 5×5×5</translation>
    </message>
    <message>
      <source>Gaussian, σ %1 mm</source>
      <translation>Gauß, σ %1 mm</translation>
    </message>
    <message>
      <source>%1 (%2 of %3 series)</source>
      <translation>%1 (%2 von %3 Serien)</translation>
    </message>
    <message>
      <source>volume %1 of %2: %3</source>
      <translation>Volumen %1 von %2: %3</translation>
    </message>
    <message>
      <source>Speckle filter: %1</source>
      <translation>Speckle-Filter: %1</translation>
    </message>
    <message>
      <source>%1; speckle filter: %2</source>
      <translation>%1; Speckle-Filter: %2</translation>
    </message>
    <message>
      <source>Volumes %1 to %2 of %3 averaged; speckle filter: %4</source>
      <translation>Volumen %1 bis %2 von %3 gemittelt; Speckle-Filter: %4</translation>
    </message>
    <message>
      <source>Volume %1 of %2; speckle filter: %3</source>
      <translation>Volumen %1 von %2; Speckle-Filter: %3</translation>
    </message>
    <message>
      <source>(%1 more when you point here)</source>
      <translation>(%1 weitere, wenn Sie hierauf zeigen)</translation>
    </message>
    <message>
      <source>What the reader chose and found:</source>
      <translation>Was beim Lesen gewählt und gefunden wurde:</translation>
    </message>
    <message>
      <source>Reader notes</source>
      <translation>Hinweise zum Lesen</translation>
    </message>
  </context>
  <context>
    <name>fp::app::SliceView</name>
    <message>
      <source>This slice is outside the crop box</source>
      <translation>Diese Schicht liegt außerhalb des Zuschnitts</translation>
    </message>
    <message>
      <source>Axial</source>
      <translation>Axial</translation>
    </message>
    <message>
      <source>Coronal</source>
      <translation>Koronal</translation>
    </message>
    <message>
      <source>Sagittal</source>
      <translation>Sagittal</translation>
    </message>
    <message>
      <source>No scan loaded

File → Open, or drop a scan file on this window</source>
      <translation>Kein Scan geladen

Datei → Scan öffnen oder eine Scandatei auf dieses Fenster ziehen</translation>
    </message>
  </context>
  <context>
    <name>fp::app::StageProgressWidget</name>
    <message>
      <source>Reading</source>
      <translation>Lesen</translation>
    </message>
    <message>
      <source>Speckle filter</source>
      <translation>Sprenkelfilter</translation>
    </message>
    <message>
      <source>Threshold</source>
      <translation>Schwellenwert</translation>
    </message>
    <message>
      <source>Keep largest piece</source>
      <translation>Größtes Stück behalten</translation>
    </message>
    <message>
      <source>Fill cavities</source>
      <translation>Hohlräume füllen</translation>
    </message>
    <message>
      <source>Surface</source>
      <translation>Oberfläche</translation>
    </message>
    <message>
      <source>Smoothing</source>
      <translation>Glättung</translation>
    </message>
    <message>
      <source>Flat base</source>
      <translation>Flache Standfläche</translation>
    </message>
    <message>
      <source>Print size, thin parts</source>
      <translation>Druckgröße, dünne Stellen</translation>
    </message>
    <message>
      <source>Reduce file size</source>
      <translation>Datei verkleinern</translation>
    </message>
    <message>
      <source>Mesh check</source>
      <translation>Netzprüfung</translation>
    </message>
    <message>
      <source>Write file</source>
      <translation>Datei schreiben</translation>
    </message>
    <message>
      <source>Verify file</source>
      <translation>Datei prüfen</translation>
    </message>
    <message>
      <source>—</source>
      <translation>—</translation>
    </message>
    <message>
      <source>Not needed in this export</source>
      <translation>In diesem Export nicht nötig</translation>
    </message>
    <message>
      <source>%1 s</source>
      <translation>%1 s</translation>
    </message>
  </context>
  <context>
    <name>UserMessages</name>
    <message>
      <source>MetaImage (.mha), NRRD, NIfTI (.nii) or Voluson (.vol)</source>
      <translation>MetaImage (.mha), NRRD, NIfTI (.nii) oder Voluson (.vol)</translation>
    </message>
    <message>
      <source>Could not open the scan</source>
      <translation>Der Scan konnte nicht geöffnet werden</translation>
    </message>
    <message>
      <source>%1 was not found. Check that the file (or the USB stick it is on) is still there, then open it again.</source>
      <translation>%1 wurde nicht gefunden. Prüfen Sie, ob die Datei (oder der USB-Stick, auf dem sie liegt) noch da ist, und öffnen Sie sie erneut.</translation>
    </message>
    <message>
      <source>The folder %1 holds no scan FetalPrint can read. Open a DICOM series folder or a single scan file.</source>
      <translation>Der Ordner %1 enthält keinen Scan, den FetalPrint lesen kann. Öffnen Sie einen DICOM-Serienordner oder eine einzelne Scandatei.</translation>
    </message>
    <message>
      <source>%1 cannot be read: you have no permission to open it. Copy it to your own folder and open the copy.</source>
      <translation>%1 kann nicht gelesen werden: Sie haben keine Berechtigung dafür. Kopieren Sie die Datei in Ihren eigenen Ordner und öffnen Sie die Kopie.</translation>
    </message>
    <message>
      <source>%1 is empty. It was probably not copied completely: copy it from the ultrasound machine again.</source>
      <translation>%1 ist leer. Sie wurde wohl nicht vollständig kopiert: Kopieren Sie sie erneut vom Ultraschallgerät.</translation>
    </message>
    <message>
      <source>%1 is not a scan FetalPrint can read. Export the volume as %2 and open that file.</source>
      <translation>%1 ist kein Scan, den FetalPrint lesen kann. Exportieren Sie das Volumen als %2 und öffnen Sie diese Datei.</translation>
    </message>
    <message>
      <source>%1 is damaged or is not the kind of file its name says. Export the volume from the ultrasound machine again as %2.</source>
      <translation>%1 ist beschädigt oder nicht die Art Datei, die der Name angibt. Exportieren Sie das Volumen erneut vom Ultraschallgerät als %2.</translation>
    </message>
    <message>
      <source>%1 stays open.</source>
      <translation>%1 bleibt geöffnet.</translation>
    </message>
    <message>
      <source>File: %1
%2</source>
      <translation>Datei: %1
%2</translation>
    </message>
    <message>
      <source>Nothing is as bright as the threshold: lower it.</source>
      <translation>Nichts ist so hell wie der Schwellenwert: Senken Sie ihn.</translation>
    </message>
    <message>
      <source>The threshold is so low that the whole scan would print as one block: raise it.</source>
      <translation>Der Schwellenwert ist so niedrig, dass der ganze Scan als ein Block gedruckt würde: Erhöhen Sie ihn.</translation>
    </message>
    <message>
      <source>The scan holds no picture to print (every voxel is alike). Open another scan.</source>
      <translation>Der Scan enthält kein druckbares Bild (alle Voxel sind gleich). Öffnen Sie einen anderen Scan.</translation>
    </message>
    <message>
      <source>The flat base cuts away the whole model: move it, or keep the other side.</source>
      <translation>Der flache Sockel schneidet das ganze Modell weg: verschieben Sie ihn oder behalten Sie die andere Seite.</translation>
    </message>
    <message>
      <source>The flat base does not cross the model: move it until the hatched side covers part of it.</source>
      <translation>Der flache Sockel schneidet das Modell nicht: verschieben Sie ihn, bis die schraffierte Seite einen Teil davon bedeckt.</translation>
    </message>
    <message>
      <source>The flat base could not be closed cleanly there: move it a little.</source>
      <translation>Der flache Sockel lässt sich dort nicht sauber schließen: verschieben Sie ihn ein wenig.</translation>
    </message>
    <message>
      <source>Nothing to print is left inside the crop box and cuts: widen the box or undo a cut.</source>
      <translation>Im Zuschnitt und nach den Schnitten bleibt nichts zu drucken: den Rahmen vergrößern oder einen Schnitt rückgängig machen.</translation>
    </message>
    <message>
      <source>Nothing would print with these settings. Try another threshold.</source>
      <translation>Mit diesen Einstellungen würde nichts gedruckt. Versuchen Sie einen anderen Schwellenwert.</translation>
    </message>
    <message>
      <source>No STL was saved</source>
      <translation>Keine STL-Datei gespeichert</translation>
    </message>
    <message>
      <source>The print did not pass the print check, so it was not saved. Try another threshold or more smoothing, then export again.</source>
      <translation>Der Druck hat die Druckprüfung nicht bestanden und wurde nicht gespeichert. Versuchen Sie einen anderen Schwellenwert oder mehr Glättung und exportieren Sie erneut.</translation>
    </message>
    <message>
      <source>No STL was saved. %1</source>
      <translation>Keine STL-Datei gespeichert. %1</translation>
    </message>
    <message>
      <source>3MF saved</source>
      <translation>3MF gespeichert</translation>
    </message>
    <message>
      <source>STL saved</source>
      <translation>STL gespeichert</translation>
    </message>
    <message>
      <source>%1 is saved in %2. Print size %3; it passed the print check, ready for the slicer.</source>
      <translation>%1 ist in %2 gespeichert. Druckgröße %3; Druckprüfung bestanden, bereit für den Slicer.</translation>
    </message>
    <message>
      <source>Warning: 1 part is thinner than 0.8 mm and may break; see the details.</source>
      <translation>Warnung: 1 Stelle ist dünner als 0,8 mm und kann brechen; siehe Details.</translation>
    </message>
    <message>
      <source>Warning: %1 parts are thinner than 0.8 mm and may break; see the details.</source>
      <translation>Warnung: %1 Stellen sind dünner als 0,8 mm und können brechen; siehe Details.</translation>
    </message>
    <message>
      <source>%1 is saved in %2, but it did not pass the print check.</source>
      <translation>%1 ist in %2 gespeichert, hat die Druckprüfung aber nicht bestanden.</translation>
    </message>
    <message>
      <source>The folder %1 does not exist (was a USB stick removed?).</source>
      <translation>Der Ordner %1 existiert nicht (wurde ein USB-Stick entfernt?).</translation>
    </message>
    <message>
      <source>%1 is a file, not a folder.</source>
      <translation>%1 ist eine Datei, kein Ordner.</translation>
    </message>
    <message>
      <source>You cannot save in the folder %1 (it is read-only).</source>
      <translation>Im Ordner %1 kann nicht gespeichert werden (er ist schreibgeschützt).</translation>
    </message>
  </context>
  <context>
    <name>fp::app::VoxelSource</name>
    <message>
      <source>The folder or file has changed since it was opened; open it again to choose from what it holds now.</source>
      <translation>Der Ordner oder die Datei hat sich seit dem Öffnen geändert; bitte erneut öffnen, um aus dem aktuellen Inhalt zu wählen.</translation>
    </message>
    <message>
      <source>That volume has another size than the one shown, so it cannot replace it.</source>
      <translation>Dieses Volumen hat eine andere Größe als das angezeigte und kann es daher nicht ersetzen.</translation>
    </message>
  </context>
  <context>
    <name>fp::app::SliceView</name>
    <message>
      <source>This slice is cut away by the flat base</source>
      <translation>Diese Schicht wird vom flachen Sockel abgeschnitten</translation>
    </message>
    <message>
      <source>flat base</source>
      <translation>flacher Sockel</translation>
    </message>
  </context>
</TS>
