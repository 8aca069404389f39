"""Exports: files other programs read (VTK surfaces for ParaView, ...)."""
