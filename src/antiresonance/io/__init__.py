"""Files in, results out: nothing below this layer reads or writes a file.

==================  =========================================================================================
``model_file``      read a model file (TOML), apply ``--set`` overrides, build it by its ``[model] type``
``model_types``     the registry of model-file builders, one entry per model type
``model_spec``      :class:`ModelSpec`, what a model file builds (model + analysis settings), and ``under``
``schema``          the declarative key schema: types, units, defaults, bounds, one-line errors naming the key path
``json_schema``     the JSON Schema of each file kind and the Markdown reference, from the same key tables
``common_sections`` the sections every model file shares: excitation, run-up, solver, response
``jeffcott_file``   the ``jeffcott`` model type's sections
``shaft_line_file`` the ``shaft_line`` model type's sections
``bearing_file``    bearing files (Reynolds geometry, load, grid, speeds, pad motion)
``limits``          the resource limits model loading shares with the commands (film cells)
``ross_file``       rotor files saved by ROSS (2.3, 3.x) read into shaft_line model data, and back to ROSS
``results``         JSON, NetCDF and figures, written atomically, with provenance
==================  =========================================================================================
"""
