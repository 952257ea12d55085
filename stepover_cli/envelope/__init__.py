"""``stepover envelope``: which obstacles the robot can step over, as a map.

Many (obstacle, robot, profile) cells, each planned (and verified), run as Dask tasks on a
local cluster by default or on any Dask scheduler; the table (envelope.csv, envelope.json) and
the map (envelope.png) are written to one folder, cell by cell, so an interrupted run resumes.
"""
