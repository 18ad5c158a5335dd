# tests of src/flux
