# Unit tests of impedance_control.
