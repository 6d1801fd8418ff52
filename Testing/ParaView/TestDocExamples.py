"""CTest Docs.PythonExamples: runs every ```python block of the given
Markdown files (docs/user-guide.md, docs/paraview.md) in this pvpython, so
the documented examples cannot rot. The blocks name the plugin and the data
as in a checkout (build/lib/.../FeatureLines.so, Data/...); they are
rewritten to this build's plugin and data folder and run in a scratch
folder. A block fails if it raises, if files it saves are missing
afterwards, or if it prints an F1 figure ("F1 0.694") that the document
does not quote (so the figures in the text stay those the code gives)."""
import argparse
import contextlib
import glob
import io
import os
import re
import sys
import traceback

parser = argparse.ArgumentParser()
parser.add_argument("--plugin", required=True)
parser.add_argument("--data", required=True)
parser.add_argument("--temp", required=True)
parser.add_argument("docs", nargs="+")
args = parser.parse_args()
os.makedirs(args.temp, exist_ok=True)
os.chdir(args.temp)

DOC_PLUGIN = "build/lib/paraview-5.11/plugins/FeatureLines/FeatureLines.so"
failures = 0
count = 0
for doc in args.docs:
    text = open(doc).read()
    for number, block in enumerate(re.findall(r"```python\n(.*?)```", text, re.S), 1):
        count += 1
        code = block.replace(DOC_PLUGIN, args.plugin).replace('"Data/', '"%s/' % args.data)
        label = "%s block %d" % (os.path.basename(doc), number)
        output = io.StringIO()
        try:
            with contextlib.redirect_stdout(output):
                exec(compile(code, label, "exec"), {"__name__": "__doc_example__"})
        except Exception:
            print(output.getvalue())
            traceback.print_exc()
            print("FAIL", label)
            failures += 1
            continue
        print(output.getvalue(), end="")
        # Figures the block prints ("F1 0.694") must be the ones the doc quotes.
        stale = [v for v in re.findall(r"F1 (\d\.\d{3})", output.getvalue()) if "F1 " + v not in text]
        if stale:
            print("FAIL %s: prints F1 %s, which %s does not quote" % (label, ", ".join(stale), doc))
            failures += 1
            continue
        saved = re.findall(r'SaveScreenshot\("([^"]+)"', code)
        missing = [f for f in saved if not glob.glob(f.replace("%s", "*"))]
        if missing:
            print("FAIL %s: did not write %s" % (label, ", ".join(missing)))
            failures += 1
        else:
            print("ok  ", label)
print("%d blocks, %d failed" % (count, failures), flush=True)
# The examples leave their views open; closing them at interpreter exit ends
# in an X error (GLXBadContext) here, so end the process directly.
sys.stderr.flush()
os._exit(1 if failures or count == 0 else 0)
