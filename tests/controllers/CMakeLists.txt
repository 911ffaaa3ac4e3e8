# placeholder: filled in by the tests/controllers work
