name: båt
