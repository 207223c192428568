# state_machine: filled in by its library and component.
