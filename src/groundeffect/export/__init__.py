"""Exports of our models to other tools: a JSBSim aircraft folder (:mod:`.jsbsim`), the
runner that flies it in JSBSim (:mod:`.jsbsim_run`, needs the optional ``jsbsim`` package), and
panel-method surfaces as VTK files for ParaView (:mod:`.panel_vtk`)."""
