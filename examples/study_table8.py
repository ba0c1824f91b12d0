"""Thin entry point: `leachate-studies table8 …` does the same (see leachate_studies.table8)."""
from leachate_studies.table8 import main

if __name__ == "__main__":
    main()
