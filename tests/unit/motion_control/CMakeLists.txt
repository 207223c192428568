# Unit tests of motion_control.
