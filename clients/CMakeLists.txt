add_subdirectory(contimo)
