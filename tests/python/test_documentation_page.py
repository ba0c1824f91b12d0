"""The documentation page inside each FMU (`documentation/index.html`), rendered by headless
Chromium (Debian's `chromium`, which `make doc-tools` installs) as a user opening it would:
the standard and interfaces of that FMU, author and licence, the variables grouped and
collapsible, the states with their derivatives, and the plot of the reference experiment,
drawn (its curves' colour is on the screenshot)."""
import re
import shutil
import subprocess
import zipfile

import numpy as np
import pytest
from PIL import Image

from conftest import ROOT

CHROMIUM = shutil.which("chromium")
CYLINDER = ROOT / "tests" / "cargo-fmu" / "cylinder" / "target" / "fmu" / "HydraulicCylinder.fmu"
PAGES = [
    (ROOT / "target" / "fmu" / "LeachateRobot.fmu", "FMI 2.0 Co-Simulation and Model Exchange"),
    (ROOT / "target" / "fmu" / "fmi3" / "LeachateRobot.fmu", "FMI 3.0 Co-Simulation and Model Exchange"),
    (ROOT / "target" / "fmu" / "ClogContact.fmu", "FMI 2.0 Co-Simulation and Model Exchange"),
    (CYLINDER, "FMI 2.0 Co-Simulation"),
]


def chromium(*args, timeout=120):
    if CHROMIUM is None:
        pytest.fail("chromium is not installed: run `make doc-tools`")
    return subprocess.run([CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
                           *args], capture_output=True, text=True, timeout=timeout)


@pytest.mark.parametrize("fmu,interfaces", PAGES, ids=lambda p: getattr(p, "name", str(p)[:12]))
def test_the_page_renders_grouped_with_its_reference_plot(fmu, interfaces, tmp_path):
    if not fmu.exists():
        pytest.fail(f"{fmu} is missing: run `make fmu` first")
    with zipfile.ZipFile(fmu) as z:
        (tmp_path / "index.html").write_bytes(z.read("documentation/index.html"))
        names = z.namelist()
        ref = next(n for n in names if n.endswith("_ref.csv"))
        outputs = z.read(ref).decode().splitlines()[0].split(",")[1:]
    url = (tmp_path / "index.html").as_uri()
    dom = chromium("--dump-dom", url)
    assert dom.returncode == 0, dom.stderr[-2000:]
    html = dom.stdout
    assert f"{interfaces}</td>" in html, html[:3000]
    assert "<th>Author</th>" in html and "<th>Licence</th>" in html
    for group in ("<summary>Outputs (", "<summary>Parameters ("):
        assert group in html, group
    # one curve per output of the reference results, each labelled
    assert html.count("<polyline") == len(outputs), (html.count("<polyline"), outputs)
    for o in outputs:
        assert o.strip('"') in html
    if "Model Exchange" in interfaces and "LeachateRobot" in fmu.name:
        assert "<summary>Continuous states (51) and their derivatives" in html
        assert re.search(r"<code>der\([^<]+\)</code>", html)
    # drawn: the first curve's colour on the screenshot
    png = tmp_path / "page.png"
    shot = chromium(f"--screenshot={png}", "--window-size=1280,2400", url)
    assert png.exists(), shot.stderr[-2000:]
    img = np.asarray(Image.open(png).convert("RGB")).astype(int)
    r, g, b = img[..., 0], img[..., 1], img[..., 2]
    blue = ((b > 120) & (b > r + 60) & (b > g + 20)).sum()  # the first curve, #1f77b4, antialiased
    assert blue > 150, f"{blue} pixels of the first curve's colour"
