"""Exports of our models to other tools: a JSBSim aircraft folder (:mod:`.jsbsim`) and the
runner that flies it in JSBSim (:mod:`.jsbsim_run`, needs the optional ``jsbsim`` package)."""
