# Unit tests of state_estimation.
