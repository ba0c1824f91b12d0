"""Thin entry point: `leachate-studies identify …` does the same (see leachate_studies.identification)."""
from leachate_studies.identification import main

if __name__ == "__main__":
    main()
