"""``python -m stealthsim``: the command line, as the ``stealthsim`` script runs it."""

from stealthsim.cli import main

if __name__ == "__main__":
    main()
