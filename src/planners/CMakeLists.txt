# The potential-field planners as OMPL planners, and the registry of every planner.
crplan_module(planners PUBLIC crplan_potential crplan_base PRIVATE Boost::headers OpenMP::OpenMP_CXX)
