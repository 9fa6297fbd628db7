"""``python -m trustnav``: the same as the ``trustnav`` command."""

from trustnav.cli import app

app()
