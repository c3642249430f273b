"""The editor's widgets, one per module; they render results and never call the core."""
