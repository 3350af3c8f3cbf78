# thin DDS node
