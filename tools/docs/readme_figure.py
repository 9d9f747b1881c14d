#!/usr/bin/env python3
"""Makes the README's figure, docs/images/readme_activations.png, from `musco report`.

Solves the rajagopal18 preset with `musco inverse --report`, keeps the page's style and the
first four figures of its activations section (two right/left pairs, as the page lays them
out), and screenshots them with headless Chromium. Run from the repository root after a
build: `tools/docs/readme_figure.py [--build build] [--output docs/images/readme_activations.png]`.
"""
import argparse
import os
import re
import subprocess
import tempfile


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--build", default="build")
    parser.add_argument("--output", default="docs/images/readme_activations.png")
    a = parser.parse_args()
    with tempfile.TemporaryDirectory() as tmp:
        page = os.path.join(tmp, "report.html")
        subprocess.run([os.path.join(a.build, "musco"), "inverse", "examples/rajagopal18_inverse.toml",
                        "--output", os.path.join(tmp, "sol.sto"), "--report", page, "--quiet"],
                       check=True, stdout=subprocess.DEVNULL)
        html = open(page, encoding="utf-8").read()
        style = re.search(r"<style>.*?</style>", html, re.S).group(0)
        start = html.index('<section id="activations">')
        section = html[start:html.index("</section>", start)]
        figures = re.findall(r'<figure class="plot".*?</figure>', section, re.S)[:4]
        wrapper = os.path.join(tmp, "figure.html")
        with open(wrapper, "w", encoding="utf-8") as f:
            f.write(f"<!DOCTYPE html><html><head><meta charset='utf-8'>{style}</head><body>"
                    f"<div class='grid'>{''.join(figures)}</div></body></html>")
        subprocess.run(["chromium", "--headless=new", "--no-sandbox", "--disable-gpu",
                        "--hide-scrollbars", "--window-size=1200,720",
                        f"--screenshot={os.path.abspath(a.output)}", f"file://{wrapper}"],
                       check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    print(a.output)


if __name__ == "__main__":
    main()
