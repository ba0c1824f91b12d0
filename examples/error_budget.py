"""Thin entry point: `leachate-studies error-budget …` does the same (see leachate_studies.error_budget)."""
from leachate_studies.error_budget import main

if __name__ == "__main__":
    main()
