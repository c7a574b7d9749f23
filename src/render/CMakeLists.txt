# Pictures of scenes, paths and results with cairo.
crplan_module(render PUBLIC crplan_scene crplan_io PkgConfig::CAIRO PRIVATE Boost::headers)
