"""Headless core of automate: procedure text in, setup, actions, LTL templates, diagnostics and plans out.

Nothing here imports textual; the editor in ``automate_tui`` only renders what this package returns.
"""
