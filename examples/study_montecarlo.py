"""Thin entry point: `leachate-studies montecarlo …` does the same (see leachate_studies.montecarlo)."""
from leachate_studies.montecarlo import main

if __name__ == "__main__":
    main()
