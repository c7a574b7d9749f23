# Input files read whole and checked YAML fields; output files written whole or not at all, checked
# targets, checked standard output.
crplan_module(io PUBLIC crplan_core yaml-cpp)
