"""python -m mslv: the mslv command."""
import sys

from .cli import main

sys.exit(main())
