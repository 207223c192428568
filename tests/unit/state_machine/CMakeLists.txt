# Unit tests of state_machine.
