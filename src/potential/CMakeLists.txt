# Potential terms, their normalised field and the end-point lattice: no OMPL.
crplan_module(potential PUBLIC crplan_collision PRIVATE Boost::headers)
