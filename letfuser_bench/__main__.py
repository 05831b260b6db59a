"""``python -m letfuser_bench`` is ``python -m letfuser_bench.run``."""
import sys

from letfuser_bench.run import main

sys.exit(main())
