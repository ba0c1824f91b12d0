"""Parameter studies on LeachateRobot.fmu with fmpy and Dask.

A case is a plain dict (see ``leachate_studies.runner``); a study is a list of cases given to
``run_cases`` (``leachate_studies.cluster``), which runs them in this process, on a Dask
LocalCluster or on an existing cluster whose workers need only fmpy and dask, writes each
result as it arrives and resumes an interrupted study. The paper's studies are modules here
and subcommands of the ``leachate-studies`` command.
"""
from .cluster import FmuPackage, Results, describe_run, run_cases
from .common import Curve, common_args, reduction, run_study, simulate_curve, write_csv
from .fmus import CLOG_FMU, OUT, ROBOT_FMU
from .runner import CaseError, Runner

__all__ = ["CLOG_FMU", "OUT", "ROBOT_FMU", "CaseError", "Curve", "FmuPackage", "Results", "Runner",
           "common_args", "describe_run", "reduction", "run_cases", "run_study", "simulate_curve", "write_csv"]
