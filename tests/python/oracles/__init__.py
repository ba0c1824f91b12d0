"""Independent implementations of the LeachateRobot's physics, each written from the
documentation alone (hydraulics/README.md, models/leachate-robot/README.md) or from another
library (Pinocchio), to judge the FMU's Model Exchange derivatives."""
