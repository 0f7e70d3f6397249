#!/usr/bin/python3
"""scripts/report.py on a small knob eval, a regress result with one failure and the shipped
knob policy's training curve: the page names only PNGs that exist and decode, the files
--png-dir writes are the same images, and the regress table lists the failure first.

  tests/report_test.py FINGERGAIT_BINARY SOURCE_DIR   (registered with ctest)
"""
import base64
import html.parser
import io
import json
import os
import subprocess
import sys
import tempfile

import matplotlib.image

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


class Images(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.images, self.rows = [], []

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "img":
            self.images.append(attrs)
        if tag == "tr" and "class" in attrs:
            self.rows.append(attrs["class"])


def decode_png(data, what):
    assert data.startswith(PNG_SIGNATURE), "%s is not a PNG" % what
    pixels = matplotlib.image.imread(io.BytesIO(data), format="png")
    assert pixels.shape[0] >= 200 and pixels.shape[1] >= 400, "%s: %s" % (what, pixels.shape)


def main():
    binary, source = sys.argv[1], sys.argv[2]
    with tempfile.TemporaryDirectory(prefix="fg_report_test_") as tmp:
        eval_json = os.path.join(tmp, "eval.json")
        with open(eval_json, "w") as out:
            subprocess.run([binary, "eval", "--task", "knob", "--goals", "6", "--seed", "3",
                            "--threads", "1", "--json"], stdout=out, check=True)
        suite = os.path.join(tmp, "suite.json")
        with open(suite, "w") as f:
            json.dump({"cases": [{"name": "small", "eval": ["--task", "knob", "--goals", "2"],
                                  "expect": {"drops": {"max": 0},
                                             "mean_cycles": {"max": 0}}}]}, f)
        results = os.path.join(tmp, "regress.json")
        status = subprocess.run([binary, "regress", suite, "--threads", "1", "--json", results],
                                stdout=subprocess.DEVNULL).returncode
        assert status == 1, "regress exit %d" % status
        page, png_dir = os.path.join(tmp, "report.html"), os.path.join(tmp, "png")
        subprocess.run([sys.executable, os.path.join(source, "scripts", "report.py"),
                        "--eval", eval_json, "--regress", results, "--curve",
                        os.path.join(source, "assets", "policies", "knob.json.curve.csv"),
                        "-o", page, "--png-dir", png_dir], check=True)

        parser = Images()
        with open(page) as f:
            parser.feed(f.read())
        names = [img["alt"] for img in parser.images]
        assert sorted(names) == ["cycles.png", "goals.png", "learning.png"], names
        for img in parser.images:
            prefix = "data:image/png;base64,"
            assert img["src"].startswith(prefix), img["src"][:40]
            data = base64.b64decode(img["src"][len(prefix):], validate=True)
            decode_png(data, img["alt"])
            with open(os.path.join(png_dir, img["alt"]), "rb") as f:
                assert f.read() == data, img["alt"] + " differs from the file --png-dir wrote"
        assert sorted(os.listdir(png_dir)) == sorted(names), os.listdir(png_dir)
        assert parser.rows == ["fail", "pass"], parser.rows
    print("report_test: ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
