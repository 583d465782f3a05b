<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>org.fetalprint.FetalPrint</id>
  <metadata_license>CC0-1.0</metadata_license>
  <name>FetalPrint</name>
  <summary>Turn a fetal 3D ultrasound scan into a model for a 3D printer</summary>
  <summary xml:lang="de">Einen fetalen 3D-Ultraschall in ein Modell für den 3D-Drucker verwandeln</summary>
  <description>
    <p>
      FetalPrint opens a 3D ultrasound volume (MetaImage, NRRD, NIfTI, GE Voluson), lets you choose the threshold
      that separates the fetus from the fluid around it while you look at the slices, and saves a closed STL file
      in millimetres that a consumer 3D printer's slicer prints without repairs.
    </p>
  </description>
  <launchable type="desktop-id">org.fetalprint.FetalPrint.desktop</launchable>
  <provides>
    <binary>fetalprint</binary>
  </provides>
  <categories>
    <category>Graphics</category>
    <category>Science</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-16"/>
  </releases>
</component>
