"""Design sweeps: many configurations derived from one base file, each solved independently.

:mod:`~groundeffect.sweeps.spec` reads a sweep file and lists its cases,
:mod:`~groundeffect.sweeps.parameters` applies one case's values to the base configuration,
:mod:`~groundeffect.sweeps.case` computes one case's rows, :mod:`~groundeffect.sweeps.runner`
runs the cases (in process, a local process pool, or Dask distributed) and streams their rows
into a resumable columnar folder, :mod:`~groundeffect.sweeps.store` reads and writes it.
"""
