# The arm's body against the scene: analytic distances, voxels and FCL.
crplan_module(collision PUBLIC crplan_scene PRIVATE crplan_io fcl dynamicedt3d)
