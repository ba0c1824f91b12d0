"""``leachate-studies <study> [options]``: the paper's studies from the command line."""
import importlib
import sys

STUDIES = {
    "table7": ("table7", "Table 7: one model error at a time (sensitivity grid)"),
    "montecarlo": ("montecarlo", "Monte Carlo of the compensator's model errors"),
    "calibration": ("calibration", "teach-in residuals and structure temperature"),
    "table8": ("table8", "Table 8: velocity ripple, tool-force step and pulse (--preset realistic: with every effect)"),
    "error-budget": ("error_budget", "the paper line's max |e| with each realistic effect alone and all together"),
    "identify": ("identification", "in-situ identification of the joint stiffnesses (and backlash), then compensation with them"),
    "clog": ("clog_coupling", "robot + ClogContact co-simulation, and the same system as an SSP"),
}


def usage() -> str:
    lines = ["usage: leachate-studies <study> [options]   (leachate-studies <study> --help)", "", "studies:"]
    lines += [f"  {name:<12} {what}" for name, (_, what) in STUDIES.items()]
    return "\n".join(lines)


def main(argv=None):
    argv = sys.argv[1:] if argv is None else list(argv)
    if not argv or argv[0] in ("-h", "--help"):
        print(usage())
        return 0
    name, rest = argv[0], argv[1:]
    if name not in STUDIES:
        print(f"leachate-studies: unknown study '{name}'\n\n{usage()}", file=sys.stderr)
        return 2
    importlib.import_module(f"leachate_studies.{STUDIES[name][0]}").main(rest)
    from . import common
    if common.FAILED:
        print(f"leachate-studies {name}: {common.FAILED} case(s) failed; their errors are in the results file",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
