"""fmu-check's description rules against a validator that shares none of their code: fmpy's
(its bundled XSD schemas of FMI 2.0 and its own rules on names, ModelStructure, start
values, causality × variability and units). ClogContact's description is broken one way at a
time; whatever fmpy finds, fmu-check must find and name too (its rules are the exporter's own
`model_description::rules`, so an exporter bug there would otherwise go unnoticed by both),
and the unbroken description must pass both."""
import json
import re
import shutil
import subprocess
import zipfile

import pytest
from fmpy.validation import validate_fmu

from conftest import ROOT, fmu_path

FMU_CHECK = ROOT / "target" / "release" / "fmu-check"


def _sub(pattern, repl, count=1):
    def apply(xml):
        new, n = re.subn(pattern, repl, xml, count=count)
        assert n, f"the mutation {pattern!r} matched nothing"
        return new
    return apply


# (what is broken): (how, what fmu-check's finding must say); each one a rule of FMI 2.0 §2.2
# that fmpy checks
MUTATIONS = {
    "no guid": (_sub(r' guid="[^"]*"', ""), "guid"),
    "a variable name twice":
        (_sub(r'name="damping"', 'name="stiffness"'), "'stiffness': the name is used twice"),
    "an element the schema does not know":
        (_sub(r"<ModelVariables>", "<ModelVariables><Bogus/>"), "<Bogus> inside <ModelVariables>"),
    "a value reference that is not a number":
        (_sub(r'valueReference="7"', 'valueReference="seven"'), "seven"),
    "parameter with continuous variability":
        (_sub(r'(name="x_clog"[^>]*)variability="fixed"', r'\1variability="continuous"'),
         "'x_clog': causality parameter with variability continuous is illegal"),
    "calculated output with a start value":
        (_sub(r'(name="penetration"[^>]*>\s*<Real)', r'\1 start="0.5"'),
         "'penetration': initial=calculated must not have a start value"),
    "an input without a start value":
        (_sub(r'(name="x_tip"[^>]*>\s*<Real[^>]*?) start="[^"]*"', r"\1"),
         "'x_tip': needs a start value"),
    "an undefined unit":
        (_sub(r'unit="N.s/m"', 'unit="furlong/fortnight"'), "'furlong/fortnight' is not in UnitDefinitions"),
    "an undefined display unit":
        (_sub(r'displayUnit="N/mm"', 'displayUnit="N/furlong"'), "'N/furlong' is not defined"),
    "an output missing from ModelStructure":
        (_sub(r'\s*<Unknown index="26" dependencies=""/>\s*</Outputs>', "\n    </Outputs>"),
         "ModelStructure/Outputs lists [14, 15, 16, 17, 18, 19, 20, 21, 22], the outputs are"),
    "a dependency on an index that does not exist":
        (_sub(r'<Unknown index="15" dependencies="12"/>', '<Unknown index="15" dependencies="12 99"/>'),
         "dependency 99 is not a variable"),
    "a ModelStructure output that is not an output":
        (_sub(r'<Unknown index="14" dependencies="11 12 13"/>',
              '<Unknown index="1" dependencies=""/><Unknown index="14" dependencies="11 12 13"/>'),
         "ModelStructure/Outputs lists [1, 14,"),
    "an illegal variable name": (_sub(r'name="label"', 'name="2label"'), "'2label': not a structured name"),
}


def _with_description(src, dst, mutate):
    with zipfile.ZipFile(src) as zin, zipfile.ZipFile(dst, "w", zipfile.ZIP_DEFLATED) as zout:
        for item in zin.infolist():
            data = zin.read(item.filename)
            if item.filename == "modelDescription.xml":
                data = mutate(data.decode()).encode()
            zout.writestr(item, data)


def _fmu_check_findings(fmu, tmp_path):
    """fmu-check's failed findings about the description (and whether it ran at all)."""
    report = tmp_path / "report.json"
    r = subprocess.run([str(FMU_CHECK), str(fmu), "--sequences", "0", "--json", str(report)],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode in (0, 1), (r.returncode, r.stderr[-2000:])
    assert "panicked" not in r.stderr, r.stderr[-2000:]
    findings = json.loads(report.read_text())["findings"]
    return [f for f in findings if not f["passed"]], r.stdout


@pytest.fixture(scope="module")
def clog():
    if not FMU_CHECK.exists():
        pytest.fail(f"{FMU_CHECK} is missing: run `make fmu` first")
    return fmu_path("ClogContact")


def test_the_unbroken_description_passes_both(clog, tmp_path):
    assert validate_fmu(clog) == []
    failed, out = _fmu_check_findings(clog, tmp_path)
    assert not failed, out


@pytest.mark.parametrize("broken", sorted(MUTATIONS))
def test_what_fmpy_finds_in_a_description_fmu_check_finds_too(clog, tmp_path, broken):
    fmu = tmp_path / "ClogContact.fmu"
    mutate, says = MUTATIONS[broken]
    _with_description(clog, fmu, mutate)
    fmpy_problems = validate_fmu(str(fmu))
    # the corpus is of breakages fmpy sees: a mutation it does not see judges nothing here
    assert fmpy_problems, f"fmpy finds nothing wrong with '{broken}'"
    failed, out = _fmu_check_findings(fmu, tmp_path)
    # the same problem, named: not just any description finding
    about_description = [f for f in failed
                         if f["check"] in ("description rules", "unpack") and says in f["detail"]]
    assert about_description, (
        f"'{broken}': fmpy reports {fmpy_problems[:3]}, fmu-check no description finding; "
        f"its failed findings: {[(f['check'], f.get('detail', '')[:200]) for f in failed]}")
    shutil.rmtree(tmp_path, ignore_errors=True)
