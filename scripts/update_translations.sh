#!/usr/bin/env bash
# Refreshes ui/translations/fetalprint_de.ts from the sources with Qt's lupdate (Debian: qt6-l10n-tools),
# keeping every translation already made. lupdate cannot resolve `namespace fp::app {`, so the contexts of the
# code's Q_OBJECT classes are qualified here as tr() sees them at run time (fp::app::MainWindow); the .ui file's
# context stays "MainWindow" (uic's). Lists what still needs translating; the build (lrelease) embeds the .qm.
set -euo pipefail
cd "$(dirname "$0")/.."
lupdate=${LUPDATE:-/usr/lib/qt6/bin/lupdate}
ts=ui/translations/fetalprint_de.ts
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$lupdate" -silent -locations none -target-language de ui/main_window.ui -ts "$work/ui.ts"
"$lupdate" -silent -locations none -target-language de src/app -ts "$work/code.ts" 2>/dev/null
python3 - "$work/ui.ts" "$work/code.ts" "$ts" <<'PY'
import sys, xml.etree.ElementTree as ET
ui_ts, code_ts, out = sys.argv[1:]
plain = {"QObject", "UserMessages", "HelpDialogs"}  # Q_DECLARE_TR_FUNCTIONS and QObject::tr contexts
old = {}
try:
    for c in ET.parse(out).getroot().iter("context"):
        for m in c.iter("message"):
            t = m.find("translation")
            if t is not None and t.text and t.get("type") not in ("unfinished", "obsolete", "vanished"):
                old[(c.findtext("name"), m.findtext("source"))] = t.text
except FileNotFoundError:
    pass
root = ET.Element("TS", version="2.1", language="de_DE")
missing = []
for path, qualify in ((ui_ts, False), (code_ts, True)):
    for c in ET.parse(path).getroot().iter("context"):
        name = c.findtext("name")
        if qualify and name not in plain and "::" not in name:
            name = "fp::app::" + name
        ctx = ET.SubElement(root, "context")
        ET.SubElement(ctx, "name").text = name
        for m in c.iter("message"):
            msg = ET.SubElement(ctx, "message")
            src = m.findtext("source")
            ET.SubElement(msg, "source").text = src
            t = ET.SubElement(msg, "translation")
            if (name, src) in old:
                t.text = old[(name, src)]
            else:
                t.set("type", "unfinished")
                missing.append(f"{name}: {src!r}")
ET.indent(root)
with open(out, "w", encoding="utf-8") as f:
    f.write('<?xml version="1.0" encoding="utf-8"?>\n<!DOCTYPE TS>\n')
    f.write(ET.tostring(root, encoding="unicode"))
    f.write("\n")
for line in missing:
    print("untranslated:", line)
PY
