# tests of src/md
