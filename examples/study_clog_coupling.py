"""Thin entry point: `leachate-studies clog …` does the same (see leachate_studies.clog_coupling)."""
from leachate_studies.clog_coupling import main

if __name__ == "__main__":
    main()
