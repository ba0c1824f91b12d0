"""Thin entry point: `leachate-studies table7 …` does the same (see leachate_studies.table7)."""
from leachate_studies.table7 import main

if __name__ == "__main__":
    main()
