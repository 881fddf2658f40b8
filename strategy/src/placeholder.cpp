// placeholder: module being written
