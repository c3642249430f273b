"""Modal screens: help, confirmations, and the plan / simulate / export dialogs."""
