# state_estimation: filled in by its library and component.
