# tests of src/sweep
