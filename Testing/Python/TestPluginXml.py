# SPDX-License-Identifier: BSD-3-Clause
"""The plugin's server-manager XML (Plugin/*.xml): one file per stage,
named after its proxy, every file listed in Plugin/CMakeLists.txt, every
property documented, and property groups in every filter of more than six
properties, each group naming properties of its proxy and no property in
two groups.

    python3 TestPluginXml.py --plugin-source Plugin
"""
import argparse
import os
import re
import sys
import xml.etree.ElementTree as ET

parser = argparse.ArgumentParser()
parser.add_argument("--plugin-source", required=True)
args = parser.parse_args()

failures = []


def check(condition, message):
    if not condition:
        failures.append(message)


listed = re.findall(r"(\w+\.xml)", open(os.path.join(args.plugin_source, "CMakeLists.txt")).read())
files = sorted(f for f in os.listdir(args.plugin_source) if f.endswith(".xml"))
check(sorted(listed) == files, "CMakeLists.txt lists %s, the folder has %s" % (sorted(listed), files))
check(len(files) >= 13, "%d XML files, expected one per stage (13)" % len(files))

for name in files:
    root = ET.parse(os.path.join(args.plugin_source, name)).getroot()
    proxies = root.findall("./ProxyGroup/SourceProxy")
    check(len(proxies) == 1, "%s: %d proxies, expected one" % (name, len(proxies)))
    for proxy in proxies:
        check(name == proxy.get("name") + ".xml", "%s holds proxy %s" % (name, proxy.get("name")))
        properties = [p for p in proxy if p.tag.endswith("Property") and p.tag != "InputProperty"]
        names = {p.get("name") for p in properties}
        for p in properties:
            check(p.find("Documentation") is not None and (p.find("Documentation").text or "").strip(),
                  "%s: property %s has no documentation" % (name, p.get("name")))
        grouped = []
        for group in proxy.findall("PropertyGroup"):
            members = [m.get("name") for m in group.findall("Property")]
            check(members, "%s: group %s is empty" % (name, group.get("label")))
            for m in members:
                check(m in names, "%s: group %s names unknown property %s" % (name, group.get("label"), m))
            grouped += members
        check(len(grouped) == len(set(grouped)), "%s: a property is in two groups" % name)
        if len(properties) > 6:
            check(len(grouped) > 0, "%s: %d properties and no property group" % (name, len(properties)))

for f in failures:
    print("FAIL:", f)
print("%d XML files checked, %d failures" % (len(files), len(failures)))
sys.exit(1 if failures else 0)
