name: båt
description: 海
