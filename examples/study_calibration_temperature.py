"""Thin entry point: `leachate-studies calibration …` does the same (see leachate_studies.calibration)."""
from leachate_studies.calibration import main

if __name__ == "__main__":
    main()
