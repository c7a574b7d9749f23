# What experiments produce, as files and charts: a benchmark's outputs and its recorded runs as render's chart data,
# the thesis sweep's files with its weight-octant chart (docs/architecture.md: above experiment and render).
crplan_module(results PUBLIC crplan_experiment crplan_render PRIVATE crplan_view crplan_io nlohmann_json::nlohmann_json)
