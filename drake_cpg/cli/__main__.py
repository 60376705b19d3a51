import sys

from drake_cpg.cli import main

sys.exit(main())
