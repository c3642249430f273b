"""The setup paragraph as the core read it: which arm carries which instrument, and its aliases."""

from __future__ import annotations

from rich.table import Table
from textual.widgets import Static

from core.types import Setup


class SetupPanel(Static):
    def on_mount(self) -> None:
        self.border_title = "Setup"
        self.update("(waiting for the analysis)")

    shown: Setup | None = None

    def show(self, setup: Setup) -> None:
        if setup == self.shown:
            return
        self.shown = setup
        if not setup.arms:
            self.update("No arms found: the first paragraph should declare the arms and their instruments.")
            return
        table = Table(box=None, show_header=True, header_style="bold", pad_edge=False, expand=True)
        table.add_column("arm")
        table.add_column("instruments")
        table.add_column("aliases", overflow="fold")
        for arm in setup.arms:
            table.add_row(arm.id, ", ".join(arm.instruments) or "-", ", ".join(arm.aliases))
        self.update(table)
