# placeholder: filled in by the tests/dynamics work
