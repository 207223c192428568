# motion_control: filled in by its library and component.
