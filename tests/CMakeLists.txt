# Integration and image tests (unit tests live beside the code in src/<module>/).
