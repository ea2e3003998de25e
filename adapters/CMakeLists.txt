# RAP adapters and the coordination libraries they wrap. Each folder is a plain library usable
# without a proxy, plus the command and the adapter that fill its coordination role.
# Each is optional (RAPTEAM_WITH_*) and finds its own dependencies; rescue is a domain that
# composes the other two.
rapteam_add_component_subdirectories()
