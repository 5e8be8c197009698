"""`python -m dtd.studies` = `dtd-studies`."""

from .cli import main

main()
