"""Copies the measured tables of a compare report into the README.

usage: readme_results.py REPORT_README README

The README marks the places with HTML comments, each pair enclosing what is replaced:
  <!-- results:made-by -->...<!-- /results:made-by -->   the report's "Made by" line
  <!-- results:table -->...<!-- /results:table -->       "All test scenarios together"
  <!-- results:significance -->...<!-- /results:significance -->
                                                        "Which differences are significant":
                                                        its introduction, the combined-fitness
                                                        table and the summary list
  <!-- results:features -->...<!-- /results:features --> "Features"
Exit status 1 naming a missing marker or report section.
"""
import re
import sys


def section(report, title):
    m = re.search(r"^## " + re.escape(title) + r"\n(.*?)(?=^## |\Z)", report, re.M | re.S)
    if not m:
        sys.exit(f"readme_results: no section '## {title}' in the report")
    return m.group(1).strip()


def significance(report):
    body = section(report, "Which differences are significant")
    intro = body.split("\n### ", 1)[0].strip()
    fitness = re.search(r"^### combined fitness\n(.*?)(?=^### |^In the tables above|\Z)", body,
                        re.M | re.S)
    summary = re.search(r"^In the tables above.*", body, re.M | re.S)
    if not fitness or not summary:
        sys.exit("readme_results: the significance section has no fitness table or summary")
    return "\n\n".join([intro, "Combined fitness:", fitness.group(1).strip(),
                        summary.group(0).strip()])


def replace(text, name, body):
    pattern = re.compile(r"(<!-- results:" + name + r" -->)(.*?)(<!-- /results:" + name + r" -->)",
                         re.S)
    if not pattern.search(text):
        sys.exit(f"readme_results: no <!-- results:{name} --> marker pair in the README")
    return pattern.sub(lambda m: m.group(1) + "\n" + body + "\n" + m.group(3), text)


def main():
    report = open(sys.argv[1]).read()
    readme = open(sys.argv[2]).read()
    made_by = next((l for l in report.splitlines() if l.startswith("Made by")), None)
    if made_by is None:
        sys.exit("readme_results: no 'Made by' line in the report")
    readme = replace(readme, "made-by", made_by)
    readme = replace(readme, "table", section(report, "All test scenarios together"))
    readme = replace(readme, "significance", significance(report))
    readme = replace(readme, "features", section(report, "Features"))
    with open(sys.argv[2], "w") as f:
        f.write(readme)


if __name__ == "__main__":
    main()
