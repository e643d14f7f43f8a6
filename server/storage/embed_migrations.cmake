# Writes OUT: a C++ file defining builtin_migrations() from the SQL files in
# DIR (NNNN_name.sql), embedded as raw string literals.
file(GLOB files ${DIR}/*.sql)
list(SORT files)
set(body "")
foreach(f ${files})
  get_filename_component(name ${f} NAME)
  string(REGEX MATCH "^[0-9]+" number ${name})
  math(EXPR version "${number}")
  file(READ ${f} sql)
  string(APPEND body "      {${version}, \"${name}\", R\"seaprop_sql(${sql})seaprop_sql\"},\n")
endforeach()
file(WRITE ${OUT}.tmp "// Generated from migrations/*.sql by embed_migrations.cmake.\n#include \"server/storage/migrations.h\"\n\nnamespace seaprop::server {\n\nconst std::vector<Migration>& builtin_migrations() {\n  static const std::vector<Migration> migrations = {\n${body}  };\n  return migrations;\n}\n\n}  // namespace seaprop::server\n")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
